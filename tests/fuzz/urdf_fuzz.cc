// Fuzz target: the URDF importer (models/urdf_import.h) — the bounded XML scan, the tree checks
// (links, parents, cycles, roots, depth), urdfdom's parse and the chain import, then, for small
// arms, the symbolic kinematics and dynamics built from the result. The chain is asked for twice:
// between "base" and "hand" (the seeds' names) and between the first and the last <link> of the
// input, so that mutated link names still reach the import. The importer documents one error,
// std::invalid_argument with a located message; anything else is a finding.
#include <stdexcept>
#include <string>
#include <vector>

#include "models/arm_functions.h"
#include "models/urdf_import.h"
#include "models/xml_prescan.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

void Import(const std::string& text, const std::string& base, const std::string& tip) {
  using namespace invoc::models;
  UrdfImportOptions o;
  o.base_link = base;
  o.tip_link = tip;
  try {
    const ArmModel m = ImportUrdf(text, o, "fuzz.urdf");
    if (m.dof() > 3) return;  // the symbolic build grows with the chain; its code paths do not
    const ArmFunctions f(m);
    const std::vector<double> q(m.dof(), 0.1);
    f.PointPositions(q);
    f.InverseDynamics(q, q, q);
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc::models;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Import(text, "base", "hand");
  std::vector<std::string> links;
  try {
    for (const XmlElement& e : ScanXml(text, "fuzz.urdf").elements)
      if (e.name == "link" && e.depth == 1 && e.Attribute("name"))
        links.push_back(*e.Attribute("name"));
  } catch (const std::invalid_argument&) {
  }
  if (links.size() >= 2) Import(text, links.front(), links.back());
  return 0;
}
