#include "core/function.h"

#include "core/op_apply.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace invoc::core {
namespace {

std::vector<const Node*> ReachableSorted(const std::vector<std::vector<Expr>>& roots) {
  std::unordered_set<const Node*> seen;
  std::vector<const Node*> stack, out;
  for (const auto& block : roots)
    for (const Expr& r : block) stack.push_back(r.node());
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second) continue;
    out.push_back(n);
    if (n->a) stack.push_back(n->a);
    if (n->b) stack.push_back(n->b);
  }
  std::sort(out.begin(), out.end(), [](const Node* x, const Node* y) { return x->id < y->id; });
  return out;
}

using internal::ApplyOp;

}  // namespace

Function::Function(std::string name, std::vector<std::vector<Expr>> inputs,
                   std::vector<std::vector<Expr>> outputs)
    : name_(std::move(name)) {
  // Register layout: [inputs][constants][temporaries].
  std::unordered_map<const Node*, std::uint32_t> reg;
  std::uint32_t next = 0;
  for (const auto& block : inputs) {
    input_offsets_.push_back(static_cast<int>(next));
    input_sizes_.push_back(static_cast<int>(block.size()));
    for (const Expr& x : block) {
      if (!x.is_symbol())
        throw std::invalid_argument("Function '" + name_ + "': input " + ToString(x) +
                                    " is not a symbol");
      if (!reg.emplace(x.node(), next++).second)
        throw std::invalid_argument("Function '" + name_ + "': symbol " + x.symbol_name() +
                                    " is an input twice");
    }
  }
  for (const auto& block : outputs) output_sizes_.push_back(static_cast<int>(block.size()));

  const std::vector<const Node*> order = ReachableSorted(outputs);
  for (const Node* n : order) {
    if (n->op == Op::kConstant) {
      reg[n] = next;
      constants_.push_back({next, n->value});
      ++next;
    } else if (n->op == Op::kSymbol && !reg.count(n)) {
      throw std::invalid_argument("Function '" + name_ + "': output depends on symbol " +
                                  Expr(n).symbol_name() + ", which is not an input");
    }
  }
  const std::uint32_t first_temp = next;

  // Liveness: position (in `order`) of the last operation reading each node.
  std::unordered_map<const Node*, std::uint32_t> last_use;
  for (std::uint32_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (n->a) last_use[n->a] = p;
    if (n->b) last_use[n->b] = p;
  }
  // Stores per node, emitted as soon as the node's value exists.
  std::unordered_map<const Node*, std::vector<std::pair<std::uint32_t, std::uint32_t>>> stores;
  for (std::uint32_t blk = 0; blk < outputs.size(); ++blk)
    for (std::uint32_t i = 0; i < outputs[blk].size(); ++i)
      stores[outputs[blk][i].node()].push_back({blk, i});
  auto emit_stores = [&](const Node* n) {
    auto it = stores.find(n);
    if (it == stores.end()) return;
    for (auto [blk, i] : it->second) tape_.push_back({Op::kSymbol, blk, reg.at(n), i, 0.0});
  };
  for (const Node* n : order)
    if (Arity(n->op) == 0) emit_stores(n);

  std::vector<std::uint32_t> free_regs;
  std::uint32_t num_temps = 0;
  for (std::uint32_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (Arity(n->op) == 0) continue;
    const std::uint32_t ra = reg.at(n->a);
    const std::uint32_t rb = n->b ? reg.at(n->b) : 0;
    // Free operand registers whose last reader is this instruction (operands are read before
    // the result is written, so the result may take an operand's register).
    auto release = [&](const Node* operand) {
      if (!operand || Arity(operand->op) == 0) return;
      if (last_use[operand] == p) free_regs.push_back(reg[operand]);
    };
    release(n->a);
    if (n->b && n->b != n->a) release(n->b);
    std::uint32_t dst;
    if (!free_regs.empty()) {
      dst = free_regs.back();
      free_regs.pop_back();
    } else {
      dst = first_temp + num_temps++;
    }
    reg[n] = dst;
    tape_.push_back({n->op, dst, ra, rb, n->value});
    emit_stores(n);
    if (!last_use.count(n)) free_regs.push_back(dst);  // an output read by nothing else
  }
  num_registers_ = static_cast<int>(first_temp + num_temps);
}

Workspace Function::MakeWorkspace(int batch_capacity) const {
  if (batch_capacity < 1) throw std::invalid_argument("MakeWorkspace: batch capacity < 1");
  Workspace ws;
  ws.batch_ = batch_capacity;
  ws.registers_.assign(static_cast<std::size_t>(num_registers_) * batch_capacity, 0.0);
  for (auto [r, v] : constants_)
    std::fill_n(ws.registers_.begin() + static_cast<std::size_t>(r) * batch_capacity,
                batch_capacity, v);
  return ws;
}

void Function::Eval(const double* const* inputs, double* const* outputs, Workspace* ws) const {
  if (ws->batch_ != 1) {
    EvalBatch(1, inputs, outputs, ws);
    return;
  }
  double* r = ws->registers_.data();
  for (std::size_t b = 0; b < input_sizes_.size(); ++b)
    std::copy_n(inputs[b], input_sizes_[b], r + input_offsets_[b]);
  for (const Instruction& in : tape_) {
    if (in.op == Op::kSymbol) {
      outputs[in.dst][in.b] = r[in.a];
    } else {
      r[in.dst] = ApplyOp(in.op, r[in.a], r[in.b], in.c);
    }
  }
}

void Function::EvalBatch(int count, const double* const* inputs, double* const* outputs,
                         Workspace* ws) const {
  const int cap = ws->batch_;
  if (count > cap) throw std::invalid_argument("EvalBatch: count exceeds workspace capacity");
  double* r = ws->registers_.data();
  for (std::size_t b = 0; b < input_sizes_.size(); ++b) {
    const int size = input_sizes_[b];
    for (int i = 0; i < size; ++i) {
      double* dst = r + static_cast<std::size_t>(input_offsets_[b] + i) * cap;
      const double* src = inputs[b] + i;
      for (int k = 0; k < count; ++k) dst[k] = src[static_cast<std::size_t>(k) * size];
    }
  }
  for (const Instruction& in : tape_) {
    const double* a = r + static_cast<std::size_t>(in.a) * cap;
    if (in.op == Op::kSymbol) {
      const int size = output_sizes_[in.dst];
      double* out = outputs[in.dst] + in.b;
      for (int k = 0; k < count; ++k) out[static_cast<std::size_t>(k) * size] = a[k];
      continue;
    }
    const double* b = r + static_cast<std::size_t>(in.b) * cap;
    double* d = r + static_cast<std::size_t>(in.dst) * cap;
    switch (in.op) {
      case Op::kAdd: for (int k = 0; k < count; ++k) d[k] = a[k] + b[k]; break;
      case Op::kSub: for (int k = 0; k < count; ++k) d[k] = a[k] - b[k]; break;
      case Op::kMul: for (int k = 0; k < count; ++k) d[k] = a[k] * b[k]; break;
      case Op::kDiv: for (int k = 0; k < count; ++k) d[k] = a[k] / b[k]; break;
      case Op::kNeg: for (int k = 0; k < count; ++k) d[k] = -a[k]; break;
      case Op::kSquare: for (int k = 0; k < count; ++k) d[k] = a[k] * a[k]; break;
      case Op::kSqrt: for (int k = 0; k < count; ++k) d[k] = std::sqrt(a[k]); break;
      default:
        for (int k = 0; k < count; ++k) d[k] = ApplyOp(in.op, a[k], b[k], in.c);
        break;
    }
  }
}

std::vector<std::vector<double>> Function::operator()(
    const std::vector<std::vector<double>>& in) const {
  if (static_cast<int>(in.size()) != num_inputs())
    throw std::invalid_argument("Function '" + name_ + "': expected " +
                                std::to_string(num_inputs()) + " input blocks, got " +
                                std::to_string(in.size()));
  std::vector<const double*> ip;
  for (int b = 0; b < num_inputs(); ++b) {
    if (static_cast<int>(in[b].size()) != input_sizes_[b])
      throw std::invalid_argument("Function '" + name_ + "': input block " + std::to_string(b) +
                                  " has " + std::to_string(in[b].size()) + " values, expected " +
                                  std::to_string(input_sizes_[b]));
    ip.push_back(in[b].data());
  }
  std::vector<std::vector<double>> out(output_sizes_.size());
  std::vector<double*> op;
  for (std::size_t b = 0; b < out.size(); ++b) {
    out[b].assign(output_sizes_[b], 0.0);
    op.push_back(out[b].data());
  }
  Workspace ws = MakeWorkspace();
  Eval(ip.data(), op.data(), &ws);
  return out;
}

std::string Function::Disassemble() const {
  std::ostringstream os;
  os << "function " << name_ << ": " << tape_.size() << " instructions, " << num_registers_
     << " registers\n";
  for (auto [r, v] : constants_) os << "  r" << r << " = " << v << '\n';
  for (const Instruction& in : tape_) {
    if (in.op == Op::kSymbol) {
      os << "  out" << in.dst << '[' << in.b << "] = r" << in.a << '\n';
    } else {
      os << "  r" << in.dst << " = " << OpName(in.op) << " r" << in.a;
      if (Arity(in.op) == 2) os << ", r" << in.b;
      if (in.op == Op::kPowConst) os << ", " << in.c;
      os << '\n';
    }
  }
  return os.str();
}

}  // namespace invoc::core
