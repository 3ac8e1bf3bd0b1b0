#include "core/function.h"

#include "core/node_map.h"
#include "core/op_apply.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace invoc::core {
namespace {

using internal::ApplyOp;
using internal::NodeMap;

constexpr std::uint32_t kNoRegister = 0xFFFFFFFFu;

}  // namespace

Function::Function(std::string name, std::vector<std::vector<Expr>> inputs,
                   std::vector<std::vector<Expr>> outputs)
    : name_(std::move(name)) {
  std::vector<const Node*> roots;
  for (const auto& block : outputs)
    for (const Expr& r : block) roots.push_back(r.node());
  NodeMap index(roots.size());
  const std::vector<const Node*> order = internal::ReachableSorted(roots, &index);

  // Register layout: [inputs][constants][temporaries]; reg[p] is order[p]'s register.
  std::vector<std::uint32_t> reg(order.size(), kNoRegister);
  std::uint32_t next = 0;
  {
    std::size_t num_inputs = 0;
    for (const auto& block : inputs) num_inputs += block.size();
    NodeMap seen(num_inputs);
    for (const auto& block : inputs) {
      input_offsets_.push_back(static_cast<int>(next));
      input_sizes_.push_back(static_cast<int>(block.size()));
      for (const Expr& x : block) {
        if (!x.is_symbol())
          throw std::invalid_argument("Function '" + name_ + "': input " + ToString(x) +
                                      " is not a symbol");
        if (!seen.Insert(x.node(), 0))
          throw std::invalid_argument("Function '" + name_ + "': symbol " + x.symbol_name() +
                                      " is an input twice");
        const int p = index.Find(x.node());
        if (p >= 0) reg[p] = next;
        ++next;
      }
    }
  }
  for (const auto& block : outputs) output_sizes_.push_back(static_cast<int>(block.size()));

  for (std::size_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (n->op == Op::kConstant) {
      reg[p] = next;
      constants_.push_back({next, n->value});
      ++next;
    } else if (n->op == Op::kSymbol && reg[p] == kNoRegister) {
      throw std::invalid_argument("Function '" + name_ + "': output depends on symbol " +
                                  Expr(n).symbol_name() + ", which is not an input");
    }
  }
  const std::uint32_t first_temp = next;

  // Operand positions, and liveness: position of the last operation reading each node.
  constexpr std::uint32_t kNever = 0xFFFFFFFFu;
  std::vector<std::uint32_t> pa(order.size(), kNever), pb(order.size(), kNever);
  std::vector<std::uint32_t> last_use(order.size(), kNever);
  for (std::uint32_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (n->a) last_use[pa[p] = static_cast<std::uint32_t>(index.Find(n->a))] = p;
    if (n->b) last_use[pb[p] = static_cast<std::uint32_t>(index.Find(n->b))] = p;
  }
  // Stores (position, block, index), emitted as soon as the node's value exists.
  struct Store {
    std::uint32_t pos, blk, i;
  };
  std::vector<Store> stores;
  for (std::uint32_t blk = 0; blk < outputs.size(); ++blk)
    for (std::uint32_t i = 0; i < outputs[blk].size(); ++i)
      stores.push_back({static_cast<std::uint32_t>(index.Find(outputs[blk][i].node())), blk, i});
  std::stable_sort(stores.begin(), stores.end(),
                   [](const Store& x, const Store& y) { return x.pos < y.pos; });
  // Leaves first (their stores are copies of inputs or constants), then the operations.
  {
    std::vector<Store> leaf_stores, op_stores;
    for (const Store& st : stores)
      (Arity(order[st.pos]->op) == 0 ? leaf_stores : op_stores).push_back(st);
    for (const Store& st : leaf_stores)
      tape_.push_back({Op::kSymbol, st.blk, reg[st.pos], st.i, 0.0});
    stores = std::move(op_stores);
  }
  std::size_t next_store = 0;
  auto emit_stores = [&](std::uint32_t p) {
    while (next_store < stores.size() && stores[next_store].pos == p) {
      const Store& st = stores[next_store++];
      tape_.push_back({Op::kSymbol, st.blk, reg[p], st.i, 0.0});
    }
  };

  std::vector<std::uint32_t> free_regs;
  std::uint32_t num_temps = 0;
  for (std::uint32_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (Arity(n->op) == 0) continue;
    const std::uint32_t ra = reg[pa[p]];
    const std::uint32_t rb = n->b ? reg[pb[p]] : 0;
    // Free operand registers whose last reader is this instruction (operands are read before
    // the result is written, so the result may take an operand's register).
    auto release = [&](std::uint32_t q) {
      if (Arity(order[q]->op) == 0) return;
      if (last_use[q] == p) free_regs.push_back(reg[q]);
    };
    release(pa[p]);
    if (n->b && n->b != n->a) release(pb[p]);
    std::uint32_t dst;
    if (!free_regs.empty()) {
      dst = free_regs.back();
      free_regs.pop_back();
    } else {
      dst = first_temp + num_temps++;
    }
    reg[p] = dst;
    tape_.push_back({n->op, dst, ra, rb, n->value});
    emit_stores(p);
    if (last_use[p] == kNever) free_regs.push_back(dst);  // an output read by nothing else
  }
  num_registers_ = static_cast<int>(first_temp + num_temps);
}

namespace {

// Batch layout: register r holds lane k (argument set k) at r * stride + k, with the stride the
// capacity rounded up to whole vectors of kVec lanes. The arithmetic that dominates the tapes
// (add, sub, mul, neg, square) runs a whole vector at a time over the used lanes, through GCC/
// Clang vector types: each lane gets the same IEEE operation as in Eval, so values do not depend
// on the batch. Lanes past `count` in the last vector hold stale values that nothing reads.
constexpr int kVec = 4;
typedef double Vec __attribute__((vector_size(kVec * sizeof(double))));

std::size_t Stride(int capacity) {
  return static_cast<std::size_t>((capacity + kVec - 1) / kVec * kVec);
}

// d = EXPR(x, y) over the vectors covering the used lanes (memcpy: registers need no vector
// alignment; both operands are loaded before the result is stored, so the result may share an
// operand's register).
#define INVOC_VECTOR_OP(EXPR)                  \
  for (int l = 0; l < vlanes; l += kVec) {     \
    Vec x, y;                                  \
    std::memcpy(&x, a + l, sizeof x);          \
    std::memcpy(&y, b + l, sizeof y);          \
    const Vec z = (EXPR);                      \
    std::memcpy(d + l, &z, sizeof z);          \
  }                                            \
  continue

}  // namespace

Workspace Function::MakeWorkspace(int batch_capacity) const {
  if (batch_capacity < 1) throw std::invalid_argument("MakeWorkspace: batch capacity < 1");
  Workspace ws;
  ws.batch_ = batch_capacity;
  const std::size_t stride = batch_capacity == 1 ? 1 : Stride(batch_capacity);
  ws.registers_.assign(static_cast<std::size_t>(num_registers_) * stride, 0.0);
  for (auto [r, v] : constants_)
    std::fill_n(ws.registers_.begin() + static_cast<std::size_t>(r) * stride, stride, v);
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

// On x86-64 compiled twice, for AVX2 and for the baseline, and chosen when the program loads
// (target_clones): AVX2 does four lanes per instruction where SSE2 does two. Neither target has
// FMA, so no multiply and add are ever contracted: every lane rounds exactly as Eval does.
// GCC only: clang wants target_clones on the first declaration (the header's) and rejects it
// here; a clang build (the sanitizer build of scripts/ci-sanitize.sh) runs the baseline.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define INVOC_BATCH_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define INVOC_BATCH_CLONES
#endif
INVOC_BATCH_CLONES
void Function::EvalBatch(int count, const double* const* inputs, double* const* outputs,
                         Workspace* ws) const {
  if (count > ws->batch_) throw std::invalid_argument("EvalBatch: count exceeds workspace capacity");
  if (ws->batch_ == 1) {
    if (count == 1) Eval(inputs, outputs, ws);
    return;
  }
  const std::size_t stride = Stride(ws->batch_);
  const int vlanes = (count + kVec - 1) / kVec * kVec;  // whole vectors covering the lanes
  double* r = ws->registers_.data();
  for (std::size_t blk = 0; blk < input_sizes_.size(); ++blk) {
    const int size = input_sizes_[blk];
    for (int i = 0; i < size; ++i) {
      double* dst = r + static_cast<std::size_t>(input_offsets_[blk] + i) * stride;
      const double* src = inputs[blk] + i;
      for (int k = 0; k < count; ++k) dst[k] = src[static_cast<std::size_t>(k) * size];
    }
  }
  for (const Instruction& in : tape_) {
    const double* a = r + static_cast<std::size_t>(in.a) * stride;
    if (in.op == Op::kSymbol) {
      const int size = output_sizes_[in.dst];
      double* out = outputs[in.dst] + in.b;
      for (int k = 0; k < count; ++k) out[static_cast<std::size_t>(k) * size] = a[k];
      continue;
    }
    const double* b = r + static_cast<std::size_t>(in.b) * stride;
    double* d = r + static_cast<std::size_t>(in.dst) * stride;
    switch (in.op) {
      case Op::kAdd: INVOC_VECTOR_OP(x + y);
      case Op::kSub: INVOC_VECTOR_OP(x - y);
      case Op::kMul: INVOC_VECTOR_OP(x * y);
      case Op::kNeg: INVOC_VECTOR_OP(-x);
      case Op::kSquare: INVOC_VECTOR_OP(x * x);
      default:
        break;
    }
    // Division, square roots and the C library's functions lane by lane, on the used lanes only
    // (a stale lane may hold anything, a 0 divisor say).
    for (int k = 0; k < count; ++k) d[k] = ApplyOp(in.op, a[k], b[k], in.c);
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
