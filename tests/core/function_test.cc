// Compiled tapes: equal to direct evaluation of the graph on random inputs; batches equal repeated
// single evaluations; register reuse; input checking; thread safety with separate workspaces.
#include "core/function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "core/derivative.h"

namespace invoc::core {
namespace {

// Outputs covering every operation, two blocks, with shared subexpressions and derivatives.
struct TestFunction {
  ExprVector x = Expr::Symbols("x", 3);
  ExprVector p = Expr::Symbols("p", 2);
  ExprVector out0, out1;
  TestFunction() {
    const Expr s = x[0] * x[1] + p[0];
    out0 = {sin(s) + cos(s) * exp(-square(x[2])),
            log(2.0 + square(x[0])) / sqrt(1.5 + tanh(x[1])),
            atan2(x[1], x[2] - 3.0) - pow(1.2 + square(p[1]), 2.7),
            tan(0.2 * x[0]) - (-x[2]),
            Expr(4.0),  // a constant output
            x[1]};      // an input as output
    out1 = Gradient(out0[0] * out0[1], x);
  }
  ExprVector all() const {
    ExprVector a = x;
    a.insert(a.end(), p.begin(), p.end());
    return a;
  }
};

TEST(Function, TapeEqualsDirectEvaluationOnRandomInputs) {
  TestFunction t;
  const Function fn("test", {t.x, t.p}, {t.out0, t.out1});
  EXPECT_EQ(fn.num_inputs(), 2);
  EXPECT_EQ(fn.num_outputs(), 2);
  EXPECT_EQ(fn.input_size(0), 3);
  EXPECT_EQ(fn.output_size(1), 3);
  Workspace ws = fn.MakeWorkspace();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(3), p(2), o0(6), o1(3);
    for (double& v : x) v = u(rng);
    for (double& v : p) v = u(rng);
    const double* in[2] = {x.data(), p.data()};
    double* out[2] = {o0.data(), o1.data()};
    fn.Eval(in, out, &ws);
    std::vector<double> all = x;
    all.insert(all.end(), p.begin(), p.end());
    // The tape performs the same operations in the same order as the graph walk: bitwise equal.
    for (int i = 0; i < 6; ++i) EXPECT_EQ(o0[i], Evaluate(t.out0[i], t.all(), all)) << i;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(o1[i], Evaluate(t.out1[i], t.all(), all)) << i;
  }
}

TEST(Function, BatchEqualsRepeatedSingleEvaluation) {
  TestFunction t;
  const Function fn("test", {t.x, t.p}, {t.out0, t.out1});
  const int count = 101;  // e.g. the nodes of a 100-interval transcription
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(3 * count), p(2 * count);
  for (double& v : x) v = u(rng);
  for (double& v : p) v = u(rng);
  std::vector<double> b0(6 * count), b1(3 * count);
  Workspace batch = fn.MakeWorkspace(128);  // capacity larger than the count
  const double* in[2] = {x.data(), p.data()};
  double* out[2] = {b0.data(), b1.data()};
  fn.EvalBatch(count, in, out, &batch);
  Workspace single = fn.MakeWorkspace();
  for (int k = 0; k < count; ++k) {
    std::vector<double> s0(6), s1(3);
    const double* sin_[2] = {x.data() + 3 * k, p.data() + 2 * k};
    double* sout[2] = {s0.data(), s1.data()};
    fn.Eval(sin_, sout, &single);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(b0[6 * k + i], s0[i]) << k << ", " << i;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(b1[3 * k + i], s1[i]) << k << ", " << i;
  }
  EXPECT_THROW(fn.EvalBatch(129, in, out, &batch), std::invalid_argument);
}

TEST(Function, ReusesRegisters) {
  // A long chain y = sin(sin(…sin(x)…)): 1000 intermediate values, but each is dead once the
  // next is computed, so a handful of registers suffice.
  const Expr x = Expr::Symbol("x");
  Expr y = x;
  for (int i = 0; i < 1000; ++i) y = sin(y);
  const Function fn("chain", {{x}}, {{y}});
  EXPECT_EQ(fn.tape_length(), 1001u);  // 1000 sines and one store
  EXPECT_LE(fn.num_registers(), 3);
  double v = 0.5;
  for (int i = 0; i < 1000; ++i) v = std::sin(v);
  EXPECT_EQ(fn({{0.5}})[0][0], v);
}

TEST(Function, WorkspaceCarriesNoStateBetweenCalls) {
  TestFunction t;
  const Function fn("test", {t.x, t.p}, {t.out0, t.out1});
  const auto first = fn({{0.1, 0.2, 0.3}, {0.4, 0.5}});
  Workspace ws = fn.MakeWorkspace();
  std::vector<double> x = {0.9, -0.8, 0.7}, p = {0.6, -0.5}, o0(6), o1(3);
  const double* in[2] = {x.data(), p.data()};
  double* out[2] = {o0.data(), o1.data()};
  fn.Eval(in, out, &ws);  // a different point first
  x = {0.1, 0.2, 0.3}, p = {0.4, 0.5};
  fn.Eval(in, out, &ws);
  EXPECT_EQ(o0, first[0]);
  EXPECT_EQ(o1, first[1]);
}

TEST(Function, ConcurrentEvaluationWithSeparateWorkspaces) {
  TestFunction t;
  const Function fn("test", {t.x, t.p}, {t.out0, t.out1});
  const auto expected = fn({{0.1, 0.2, 0.3}, {0.4, 0.5}});
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      Workspace ws = fn.MakeWorkspace();
      std::vector<double> x = {0.1, 0.2, 0.3}, p = {0.4, 0.5}, o0(6), o1(3);
      const double* in[2] = {x.data(), p.data()};
      double* out[2] = {o0.data(), o1.data()};
      for (int r = 0; r < 1000; ++r) fn.Eval(in, out, &ws);
      results[k] = o0;
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& r : results) EXPECT_EQ(r, expected[0]);
}

TEST(Function, RejectsBadInputs) {
  const Expr x = Expr::Symbol("x"), y = Expr::Symbol("y");
  EXPECT_THROW(Function("f", {{x + 1.0}}, {{x}}), std::invalid_argument);  // not a symbol
  EXPECT_THROW(Function("f", {{x}, {x}}, {{x}}), std::invalid_argument);   // twice
  EXPECT_THROW(Function("f", {{x}}, {{x * y}}), std::invalid_argument);    // y missing
  const Function fn("f", {{x}}, {{x}});
  EXPECT_THROW(fn({{1.0, 2.0}}), std::invalid_argument);
  EXPECT_THROW(fn({}), std::invalid_argument);
  EXPECT_THROW(fn.MakeWorkspace(0), std::invalid_argument);
}

TEST(Function, DisassemblesTheTape) {
  const Expr x = Expr::Symbol("x");
  const Function fn("f", {{x}}, {{sin(x) + 2.0}});
  const std::string listing = fn.Disassemble();
  EXPECT_NE(listing.find("sin"), std::string::npos);
  EXPECT_NE(listing.find("out0[0]"), std::string::npos);
}

}  // namespace
}  // namespace invoc::core
