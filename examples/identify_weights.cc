// The in-process API: load an identify file, identify its weights through pipeline/, print them.
//   identify_weights [FILE]     (default: examples/identify-planar.yaml)
// Prints "status WORD" and one "TERM WEIGHT" line per cost term (%.17g); exit status 0 solved,
// 1 not converged, 2 bad input — as `invoc identify FILE`, whose result.json has the same weights.
#include <cstdio>
#include <exception>
#include <string>

#include "pipeline/identify.h"
#include "pipeline/identify_input.h"

int main(int argc, char** argv) {
  namespace pipeline = invoc::pipeline;
  const std::string file = argc > 1 ? argv[1] : INVOC_EXAMPLES_DIR "/identify-planar.yaml";
  try {
    const pipeline::IdentifyInput input = pipeline::LoadIdentifyInput(file);
    pipeline::IdentifyOptions options;
    options.file = file;
    const pipeline::IdentifyResult result = pipeline::Identify(input, options);
    std::printf("status %s\n", result.report.status.c_str());
    for (std::size_t i = 0; i < result.terms.size(); ++i)
      std::printf("%s %.17g\n", result.terms[i].c_str(), result.weights[i]);
    return result.converged ? 0 : 1;
  } catch (const std::exception& e) {  // dsl::InputError, problems::DataError: FILE:LINE:COL
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
