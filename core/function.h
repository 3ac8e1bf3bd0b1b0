// A compiled function: expression outputs of symbolic inputs, lowered to a flat instruction tape
// with register reuse and evaluated on doubles.
//
// A `Function` is immutable after construction and may be shared between threads; all scratch
// lives in a caller-owned `Workspace` (made by MakeWorkspace), so evaluation allocates nothing.
//
// Inputs and outputs come in blocks (for example x, then multipliers λ). Evaluation reads block b
// from inputs[b] (contiguous doubles, the block's length) and writes output block b to outputs[b].
//
// Batch evaluation runs the same tape over `count` independent argument sets in a
// structure-of-arrays layout: every instruction loops over the batch, so the interpreter's
// dispatch cost is paid once per instruction rather than once per instruction and node, and the
// arithmetic runs on whole vectors of 4 lanes (AVX2 where the processor has it, chosen at load
// time; SSE2 otherwise), bitwise equal to Eval. Node-structured NLPs evaluate one node function
// over all N+1 nodes so.
#ifndef INVOC_CORE_FUNCTION_H_
#define INVOC_CORE_FUNCTION_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/expr.h"

namespace invoc::core {

class Function;

/// Scratch registers for one evaluation (or one batch) of one Function.
class Workspace {
 public:
  Workspace() = default;
  int batch_capacity() const { return batch_; }

 private:
  friend class Function;
  std::vector<double> registers_;
  int batch_ = 0;
};

class Function {
 public:
  Function() = default;
  /// Compiles outputs of the given input symbols. Throws std::invalid_argument if an input is
  /// not a symbol, a symbol appears twice, or an output depends on a symbol not among the inputs.
  Function(std::string name, std::vector<std::vector<Expr>> inputs,
           std::vector<std::vector<Expr>> outputs);

  const std::string& name() const { return name_; }
  int num_inputs() const { return static_cast<int>(input_sizes_.size()); }
  int num_outputs() const { return static_cast<int>(output_sizes_.size()); }
  int input_size(int block) const { return input_sizes_[block]; }
  int output_size(int block) const { return output_sizes_[block]; }
  /// Instructions on the tape (arithmetic and stores; loads of inputs are block copies).
  std::size_t tape_length() const { return tape_.size(); }
  /// Registers a workspace holds per batch element (inputs, constants, temporaries).
  int num_registers() const { return num_registers_; }

  /// A workspace for batches of up to `batch_capacity` argument sets.
  Workspace MakeWorkspace(int batch_capacity = 1) const;

  /// One evaluation. inputs[b] holds input_size(b) doubles; outputs[b] receives output_size(b).
  void Eval(const double* const* inputs, double* const* outputs, Workspace* ws) const;

  /// `count` evaluations: argument set k of block b starts at inputs[b] + k * input_size(b), and
  /// its results at outputs[b] + k * output_size(b). count ≤ ws->batch_capacity().
  void EvalBatch(int count, const double* const* inputs, double* const* outputs,
                 Workspace* ws) const;

  /// Convenience for tests and tools: allocates.
  std::vector<std::vector<double>> operator()(const std::vector<std::vector<double>>& in) const;

  /// Human-readable tape listing.
  std::string Disassemble() const;

 private:
  struct Instruction {
    Op op;               // arithmetic op; kSymbol is reused as "store"
    std::uint32_t dst;   // register, or for a store: output block
    std::uint32_t a;     // register
    std::uint32_t b;     // register, or for a store: index in the output block
    double c;            // exponent of kPowConst
  };

  std::string name_;
  std::vector<int> input_sizes_;
  std::vector<int> input_offsets_;  // register of each input block's first element
  std::vector<int> output_sizes_;
  std::vector<std::pair<std::uint32_t, double>> constants_;  // (register, value)
  std::vector<Instruction> tape_;
  int num_registers_ = 0;
};

}  // namespace invoc::core

#endif  // INVOC_CORE_FUNCTION_H_
