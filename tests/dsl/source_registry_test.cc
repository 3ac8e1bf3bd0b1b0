// Problem sources by name (dsl/source_registry.h): every format the schema accepts for
// source.tracking.format has a loader, a TUM Kitchen reach read through a problem file is the
// very recording a cluster file's source gives for that segment, and the segment choice and
// format-specific keys are errors at their FILE:LINE:COL.
#include "dsl/source_registry.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "dsl/problem_schema.h"
#include "dsl/source_loader.h"
#include "problems/tracking_source.h"

namespace invoc::dsl {
namespace {

const std::string kRoot = std::string(INVOC_SOURCE_DIR);
const std::string kKitchen = kRoot + "/data/synthetic-kitchen/poses.csv";

/// A human-arm identify file whose source.tracking is `tracking` (a YAML flow map's inside).
std::string ProblemText(const std::string& tracking) {
  return "model: human-arm\ndiscretization: { intervals: 20 }\ncosts: [hand_jerk, joint_jerk]\n"
         "source:\n  tracking: { " + tracking + " }\n";
}

ProblemSpec Parse(const std::string& tracking) {
  return ParseProblem(ProblemText(tracking), "test.yaml", kRoot);
}

template <typename F>
InputError ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, 0, "");
}

TEST(SourceRegistry, EverySchemaFormatAndKindIsRegistered) {
  const SourceRegistry& r = SourceRegistry::Builtin();
  // Each tracking format of the schema resolves to a registered loader.
  for (const std::string& format : TrackingFormats()) {
    SourceSpec s;
    s.kind = "tracking";
    s.format = format;
    const SourceInfo* info = r.Find(SourceName(s));
    ASSERT_NE(info, nullptr) << format;
    EXPECT_TRUE(static_cast<bool>(info->load)) << format;
  }
  SourceSpec columns;
  columns.kind = "tracking";
  columns.columns = ColumnMapSpec{};
  ASSERT_NE(r.Find(SourceName(columns)), nullptr);
  EXPECT_TRUE(static_cast<bool>(r.Find(SourceName(columns))->load));
  // The other kinds of source: are registered too (without a recording loader).
  for (const std::string& kind : SourceKinds()) {
    if (kind == "tracking") continue;
    SourceSpec s;
    s.kind = kind;
    ASSERT_NE(r.Find(SourceName(s)), nullptr) << kind;
  }
  for (const char* name : {"synthetic", "cluster"}) EXPECT_NE(r.Find(name), nullptr) << name;
  SourceRegistry mine;
  mine.Add({"x", "", "", "", nullptr});
  EXPECT_THROW(mine.Add({"x", "", "", "", nullptr}), std::invalid_argument);
}

TEST(SourceRegistry, TumKitchenReachIsTheClusterSourcesSegment) {
  const std::string keys = "segmentation: labels, rate: 50";
  // The cluster file's path: ParseTrackingSource + problems::LoadTrackingSource.
  const ClusterFileSpec cluster = ParseClusterFile(
      "source:\n  tracking: { folder: " + kRoot + "/data/synthetic-kitchen, " + keys +
          " }\ncluster: { k: 2 }\n",
      "cluster.yaml", kRoot);
  const std::vector<problems::NamedRecording> all = problems::LoadTrackingSource(cluster.tracking);
  ASSERT_GE(all.size(), 3u);
  for (std::size_t i : {std::size_t{0}, std::size_t{2}, all.size() - 1}) {
    const ProblemSpec spec = Parse("file: " + kKitchen + ", format: tum-kitchen, " + keys +
                                   ", segment: " + std::to_string(i));
    const SourceRecording got = LoadSourceRecording(spec);
    const models::Recording& want = all[i].recording;
    EXPECT_EQ(got.name, all[i].name);
    // The same code on the same options: equal to the last bit.
    EXPECT_EQ(got.recording.t, want.t);
    EXPECT_EQ(got.recording.hand, want.hand);
    EXPECT_EQ(got.recording.elbow, want.elbow);
    EXPECT_EQ(got.recording.hand_before, want.hand_before);
    EXPECT_EQ(got.recording.hand_after, want.hand_after);
    EXPECT_EQ(got.trajectory.hand, want.hand);
    EXPECT_FALSE(want.elbow.empty());
    // By name, the same reach.
    const SourceRecording by_name = LoadSourceRecording(
        Parse("file: " + kKitchen + ", format: tum-kitchen, " + keys + ", segment: " + got.name));
    EXPECT_EQ(by_name.recording.hand, want.hand);
  }
}

TEST(SourceRegistry, SegmentErrorsArePlaced) {
  // Several reaches and no segment: at the source, naming the choices.
  const ProblemSpec several = Parse("file: " + kKitchen + ", format: tum-kitchen");
  const InputError e1 = ErrorOf([&] { LoadSourceRecording(several); });
  EXPECT_EQ(e1.line(), 5) << e1.what();
  EXPECT_EQ(e1.column(), 3) << e1.what();
  EXPECT_NE(std::string(e1.what()).find("reaching motions; choose one with source.tracking.segment"),
            std::string::npos)
      << e1.what();
  // An unknown segment: at its value.
  const ProblemSpec unknown = Parse("file: " + kKitchen + ", format: tum-kitchen, segment: 999");
  const InputError e2 = ErrorOf([&] { LoadSourceRecording(unknown); });
  EXPECT_EQ(e2.line(), 5);
  const std::string before = "  tracking: { file: " + kKitchen + ", format: tum-kitchen, segment: ";
  EXPECT_EQ(e2.column(), static_cast<int>(before.size()) + 1) << e2.what();
  EXPECT_NE(std::string(e2.what()).find("source.tracking.segment: no reaching motion '999'"),
            std::string::npos)
      << e2.what();
}

TEST(SourceRegistry, TumKeysAreRefusedForCsvAndColumnsForTum) {
  const std::string csv = kRoot + "/data/human-reach.csv";
  for (const char* key : {"segment: 1", "segmentation: labels", "rest_window: 0.1"}) {
    const InputError e = ErrorOf([&] { Parse("file: " + csv + ", " + key); });
    EXPECT_NE(std::string(e.what()).find("only with format tum-kitchen"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 5);
  }
  const InputError e = ErrorOf([&] {
    Parse("file: " + kKitchen + ", format: tum-kitchen, columns: { hand: [a, b, c] }");
  });
  EXPECT_NE(std::string(e.what()).find("a column map goes with format csv"), std::string::npos)
      << e.what();
  // A TUM key's own range check is the cluster file's (one parser).
  const InputError r = ErrorOf([&] { Parse("file: " + kKitchen + ", format: tum-kitchen, rate: 20000"); });
  EXPECT_NE(std::string(r.what()).find("source.tracking.rate: at most 10000 Hz"), std::string::npos)
      << r.what();
}

TEST(SourceRegistry, CsvSourceIsTheFileAsRead) {
  const std::string csv = kRoot + "/data/human-reach.csv";
  const SourceRecording got = LoadSourceRecording(Parse("file: " + csv));
  const problems::Trajectory t = problems::ReadTrajectoryCsv(csv);
  const models::Recording want = t.ToRecording();
  EXPECT_EQ(got.recording.t, want.t);
  EXPECT_EQ(got.recording.hand, want.hand);
  EXPECT_EQ(got.trajectory.q, t.q);
  EXPECT_EQ(got.name, "human-reach");
}

TEST(SourceRegistry, ARobotSourceIsNotARecording) {
  const std::string text =
      "model: icub-arm\ncosts: [hand_jerk]\nsource:\n  icub: { goal: [-0.25, -0.1, 0.1] }\n";
  const ProblemSpec spec = ParseProblem(text, "test.yaml", kRoot);
  const InputError e = ErrorOf([&] { LoadSourceRecording(spec); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("source.icub: not a recorded motion"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace invoc::dsl
