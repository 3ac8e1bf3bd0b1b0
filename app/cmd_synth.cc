// invoc synth FILE [--out DIR]: a synthetic set of kitchen-like demonstrations (problems/
// synthetic.h) from a YAML description (docs/sources.md): forward solves of the arm model with
// each motion type's hidden weights, written in the TUM Kitchen layout (poses.csv, labels.csv)
// with ground_truth.json (motion type and hidden weights per segment). Exit status 0, 1 when a
// forward solve did not converge (nothing written), 2 bad input.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "dsl/source_loader.h"
#include "dsl/input_error.h"
#include "pipeline/synthesize.h"
#include "report/synth_result.h"

namespace invoc::app {
namespace {
struct SynthOptions {
  std::string file;
  std::string out;
  bool quiet = false;
};

/// "  solve N: STATUS, I iterations, T s" after each forward solve.
class SynthPrinter : public pipeline::Observer {
 public:
  void OnRun(const pipeline::RunEvent& run) override {
    std::printf("  %s\n", run.detail.c_str());
  }
};

int RunSynth(const SynthOptions& opts) {
  namespace fs = std::filesystem;
  pipeline::SynthesizeOptions synth_options;  // its clock starts here: total_s includes loading
  dsl::SynthFileSpec file;
  try {
    file = dsl::LoadSynthFile(opts.file);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = OutputPath(opts.out, opts.file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "synth", out, {opts.file}, {"poses.csv", "labels.csv", "ground_truth.json"});
  if (!folder) return kExitBadInput;
  SynthPrinter printer;
  pipeline::SynthesizeResult result;
  try {
    result = pipeline::Synthesize(file, synth_options,
                                  opts.quiet ? pipeline::SilentObserver() : printer);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (!result.solved()) {  // nothing written: a set with a gap is no set
    std::cerr << opts.file << ": " << result.message << "\n";
    return kExitNotConverged;
  }
  try {
    report::WriteSynthResult(out, file, result, opts.file);
  } catch (const std::exception& e) {
    std::cerr << "invoc synth: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet)
    std::printf("invoc synth: %zu demonstrations, %zu frames -> %s\n", result.set.segments.size(),
                result.set.time.size(), out.string().c_str());
  return kExitSuccess;
}
}  // namespace

void RegisterSynthCommand(CommandRegistry& registry) {
  SynthOptions& opts = registry.Options<SynthOptions>();
  CLI::App* cmd = registry.Add(
      "synth",
      "generate synthetic kitchen demonstrations: forward solves with hidden weights per motion "
      "type, written in the TUM Kitchen layout with ground_truth.json",
      [&opts] { return RunSynth(opts); });
  cmd->add_option("FILE", opts.file, "synthetic-set file (YAML, docs/sources.md)")->required();
  cmd->add_option("--out", opts.out, "output folder (default: results/<FILE stem>)");
  cmd->add_flag("--quiet", opts.quiet, "no progress lines");
  cmd->footer("Writes poses.csv, labels.csv and ground_truth.json into --out. Exit status: 0 "
              "success, 1 a forward solve did not converge, 2 bad input.");
}

}  // namespace invoc::app
