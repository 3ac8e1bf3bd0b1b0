#include "core/expr.h"

#include "core/op_apply.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace invoc::core {
namespace {

std::uint64_t Bits(double v) {
  if (v == 0.0) v = 0.0;  // -0 and +0 are one constant
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// Hash-consing key: operation, operands and the bit pattern of the value.
std::uint64_t KeyHash(Op op, const Node* a, const Node* b, std::uint64_t bits) {
  std::uint64_t h = static_cast<std::uint64_t>(op) * 0x9E3779B97F4A7C15ULL;
  auto mix = [&h](std::uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  };
  mix(a ? a->id : 0xFFFFFFFFULL);
  mix(b ? b->id : 0xFFFFFFFFULL);
  mix(bits);
  return h ^ (h >> 29);
}

// The process-wide node pool. Nodes are never freed, so `const Node*` handles stay valid.
// The hash-consing table is open-addressed: one flat array of (hash, node) slots probed
// linearly, the key compared against the node itself, so a look-up touches one or two cache
// lines instead of a chain of separately allocated entries.
class Pool {
 public:
  static Pool& Get() {
    static Pool* pool = new Pool();  // intentionally leaked: handles may outlive static dtors
    return *pool;
  }

  const Node* Make(Op op, const Node* a, const Node* b, double value) {
    const std::uint64_t bits = Bits(value);
    const std::uint64_t h = KeyHash(op, a, b, bits);
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t s = static_cast<std::size_t>(h) & mask_;
    for (;; s = (s + 1) & mask_) {
      const Slot& slot = slots_[s];
      if (!slot.node) break;
      if (slot.hash == h) {
        const Node* n = slot.node;
        if (n->op == op && n->a == a && n->b == b && Bits(n->value) == bits) return n;
      }
    }
    nodes_.push_back(Node{op, static_cast<std::uint32_t>(nodes_.size()), value, a, b});
    const Node* n = &nodes_.back();
    slots_[s] = {h, n};
    if (2 * ++size_ > slots_.size()) Grow();
    return n;
  }

  // Symbols are not hash-consed: each call is a new symbol. The name index is kept in `value`.
  const Node* MakeSymbol(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    names_.push_back(name);
    nodes_.push_back(Node{Op::kSymbol, static_cast<std::uint32_t>(nodes_.size()),
                          static_cast<double>(names_.size() - 1), nullptr, nullptr});
    return &nodes_.back();
  }

  const std::string& Name(const Node* n) {
    std::lock_guard<std::mutex> lock(mutex_);
    return names_[static_cast<std::size_t>(n->value)];
  }

  std::size_t Size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return nodes_.size();
  }

 private:
  struct Slot {
    std::uint64_t hash;
    const Node* node;
  };

  Pool() : slots_(1 << 16, Slot{0, nullptr}), mask_((1 << 16) - 1) {}

  // Doubles the table (load factor ≤ 1/2); the caller holds the lock.
  void Grow() {
    std::vector<Slot> old(2 * slots_.size(), Slot{0, nullptr});
    old.swap(slots_);
    mask_ = slots_.size() - 1;
    for (const Slot& e : old) {
      if (!e.node) continue;
      std::size_t s = static_cast<std::size_t>(e.hash) & mask_;
      while (slots_[s].node) s = (s + 1) & mask_;
      slots_[s] = e;
    }
  }

  std::mutex mutex_;
  std::deque<Node> nodes_;  // deque: push_back never moves existing nodes
  std::deque<std::string> names_;
  std::vector<Slot> slots_;
  std::size_t mask_;
  std::size_t size_ = 0;
};

const Node* Constant(double v) { return Pool::Get().Make(Op::kConstant, nullptr, nullptr, v); }

Expr Make(Op op, const Expr& a, const Expr& b = Expr(static_cast<const Node*>(nullptr)),
          double value = 0.0) {
  return Expr(Pool::Get().Make(op, a.node(), b.node(), value));
}

}  // namespace

int Arity(Op op) {
  switch (op) {
    case Op::kConstant:
    case Op::kSymbol:
      return 0;
    case Op::kAdd:
    case Op::kSub:
    case Op::kMul:
    case Op::kDiv:
    case Op::kAtan2:
      return 2;
    default:
      return 1;
  }
}

const char* OpName(Op op) {
  switch (op) {
    case Op::kConstant: return "const";
    case Op::kSymbol: return "symbol";
    case Op::kAdd: return "add";
    case Op::kSub: return "sub";
    case Op::kMul: return "mul";
    case Op::kDiv: return "div";
    case Op::kNeg: return "neg";
    case Op::kSquare: return "sq";
    case Op::kSqrt: return "sqrt";
    case Op::kPowConst: return "pow";
    case Op::kExp: return "exp";
    case Op::kLog: return "log";
    case Op::kSin: return "sin";
    case Op::kCos: return "cos";
    case Op::kTan: return "tan";
    case Op::kTanh: return "tanh";
    case Op::kAtan2: return "atan2";
  }
  return "?";
}

// The constants 0 and 1 are built once: default-constructed Exprs and the derivative passes use
// them constantly.
namespace {
const Node* Zero() {
  static const Node* const zero = Constant(0.0);
  return zero;
}
const Node* One() {
  static const Node* const one = Constant(1.0);
  return one;
}
}  // namespace

Expr::Expr() : node_(Zero()) {}
Expr::Expr(double value)
    : node_(value == 0.0 ? Zero() : value == 1.0 ? One() : Constant(value)) {}

Expr Expr::Symbol(const std::string& name) { return Expr(Pool::Get().MakeSymbol(name)); }

std::vector<Expr> Expr::Symbols(const std::string& name, int n) {
  std::vector<Expr> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(Symbol(name + "_" + std::to_string(i)));
  return out;
}

double Expr::constant_value() const {
  if (!is_constant()) throw std::logic_error("Expr::constant_value on a non-constant node");
  return node_->value;
}

const std::string& Expr::symbol_name() const {
  if (!is_symbol()) throw std::logic_error("Expr::symbol_name on a non-symbol node");
  return Pool::Get().Name(node_);
}

Expr& Expr::operator+=(const Expr& o) { return *this = *this + o; }
Expr& Expr::operator-=(const Expr& o) { return *this = *this - o; }
Expr& Expr::operator*=(const Expr& o) { return *this = *this * o; }
Expr& Expr::operator/=(const Expr& o) { return *this = *this / o; }

// Binary operations fold constants, apply the trivial identities, and order commutative operands
// by id so that equal sums and products hash to one node.
Expr operator+(const Expr& a, const Expr& b) {
  if (a.is_constant() && b.is_constant()) return Expr(a.constant_value() + b.constant_value());
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  if (b.op() == Op::kNeg) return a - b.operand(0);
  if (a.op() == Op::kNeg) return b - a.operand(0);
  if (a.same(b)) return 2.0 * a;
  return a.id() < b.id() ? Make(Op::kAdd, a, b) : Make(Op::kAdd, b, a);
}

Expr operator-(const Expr& a, const Expr& b) {
  if (a.is_constant() && b.is_constant()) return Expr(a.constant_value() - b.constant_value());
  if (b.is_zero()) return a;
  if (a.is_zero()) return -b;
  if (a.same(b)) return Expr(0.0);
  if (b.op() == Op::kNeg) return a + b.operand(0);
  return Make(Op::kSub, a, b);
}

Expr operator*(const Expr& a, const Expr& b) {
  if (a.is_constant() && b.is_constant()) return Expr(a.constant_value() * b.constant_value());
  if (a.is_zero() || b.is_zero()) return Expr(0.0);
  if (a.is_constant(1.0)) return b;
  if (b.is_constant(1.0)) return a;
  if (a.is_constant(-1.0)) return -b;
  if (b.is_constant(-1.0)) return -a;
  if (a.same(b)) return square(a);
  if (a.op() == Op::kNeg && b.op() == Op::kNeg) return a.operand(0) * b.operand(0);
  if (a.op() == Op::kNeg) return -(a.operand(0) * b);
  if (b.op() == Op::kNeg) return -(a * b.operand(0));
  // Constants first: keeps c*x canonical and lets c1*(c2*x) fold.
  if (b.is_constant()) return b * a;
  if (a.is_constant() && b.op() == Op::kMul && b.operand(0).is_constant())
    return Expr(a.constant_value() * b.operand(0).constant_value()) * b.operand(1);
  if (a.is_constant()) return Make(Op::kMul, a, b);
  return a.id() < b.id() ? Make(Op::kMul, a, b) : Make(Op::kMul, b, a);
}

Expr operator/(const Expr& a, const Expr& b) {
  if (a.is_constant() && b.is_constant()) return Expr(a.constant_value() / b.constant_value());
  if (a.is_zero()) return Expr(0.0);
  if (b.is_constant(1.0)) return a;
  if (b.is_constant(-1.0)) return -a;
  if (a.same(b)) return Expr(1.0);
  return Make(Op::kDiv, a, b);
}

Expr operator-(const Expr& a) {
  if (a.is_constant()) return Expr(-a.constant_value());
  if (a.op() == Op::kNeg) return a.operand(0);
  if (a.op() == Op::kSub) return Make(Op::kSub, a.operand(1), a.operand(0));
  return Make(Op::kNeg, a);
}

Expr square(const Expr& a) {
  if (a.is_constant()) return Expr(a.constant_value() * a.constant_value());
  if (a.op() == Op::kNeg) return square(a.operand(0));
  if (a.op() == Op::kSqrt) return a.operand(0);
  return Make(Op::kSquare, a);
}

Expr sqrt(const Expr& a) {
  if (a.is_constant()) return Expr(std::sqrt(a.constant_value()));
  return Make(Op::kSqrt, a);
}

Expr pow(const Expr& a, double p) {
  if (p == 0.0) return Expr(1.0);
  if (p == 1.0) return a;
  if (p == 2.0) return square(a);
  if (p == 0.5) return sqrt(a);
  if (p == -1.0) return 1.0 / a;
  if (a.is_constant()) return Expr(std::pow(a.constant_value(), p));
  return Make(Op::kPowConst, a, Expr(static_cast<const Node*>(nullptr)), p);
}

#define INVOC_UNARY(fname, opcode, fold)                          \
  Expr fname(const Expr& a) {                                     \
    if (a.is_constant()) return Expr(fold(a.constant_value()));   \
    return Make(opcode, a);                                       \
  }
INVOC_UNARY(exp, Op::kExp, std::exp)
INVOC_UNARY(log, Op::kLog, std::log)
INVOC_UNARY(sin, Op::kSin, std::sin)
INVOC_UNARY(cos, Op::kCos, std::cos)
INVOC_UNARY(tan, Op::kTan, std::tan)
INVOC_UNARY(tanh, Op::kTanh, std::tanh)
#undef INVOC_UNARY

Expr atan2(const Expr& y, const Expr& x) {
  if (y.is_constant() && x.is_constant())
    return Expr(std::atan2(y.constant_value(), x.constant_value()));
  return Make(Op::kAtan2, y, x);
}

Expr smooth_abs(const Expr& a, double eps) { return sqrt(square(a) + eps * eps) - eps; }

Expr smooth_max(const Expr& a, const Expr& b, double eps) {
  return 0.5 * (a + b + sqrt(square(a - b) + eps * eps));
}


double Evaluate(const Expr& e, const std::vector<Expr>& symbols,
                const std::vector<double>& values) {
  if (symbols.size() != values.size())
    throw std::invalid_argument("Evaluate: symbols and values differ in length");
  std::unordered_map<const Node*, double> memo;
  for (std::size_t i = 0; i < symbols.size(); ++i) memo[symbols[i].node()] = values[i];
  // Iterative post-order walk (expressions can be deep).
  std::vector<const Node*> stack{e.node()};
  while (!stack.empty()) {
    const Node* n = stack.back();
    if (memo.count(n)) {
      stack.pop_back();
      continue;
    }
    if (n->op == Op::kConstant) {
      memo[n] = n->value;
      stack.pop_back();
      continue;
    }
    if (n->op == Op::kSymbol)
      throw std::invalid_argument("Evaluate: no value for symbol " + Expr(n).symbol_name());
    bool ready = true;
    if (!memo.count(n->a)) {
      stack.push_back(n->a);
      ready = false;
    }
    if (n->b && !memo.count(n->b)) {
      stack.push_back(n->b);
      ready = false;
    }
    if (!ready) continue;
    memo[n] = internal::ApplyOp(n->op, memo[n->a], n->b ? memo[n->b] : 0.0, n->value);
    stack.pop_back();
  }
  return memo[e.node()];
}

namespace {
Expr Rebuild(const Node* n, const Expr& a, const Expr& b) {
  switch (n->op) {
    case Op::kAdd: return a + b;
    case Op::kSub: return a - b;
    case Op::kMul: return a * b;
    case Op::kDiv: return a / b;
    case Op::kNeg: return -a;
    case Op::kSquare: return square(a);
    case Op::kSqrt: return sqrt(a);
    case Op::kPowConst: return pow(a, n->value);
    case Op::kExp: return exp(a);
    case Op::kLog: return log(a);
    case Op::kSin: return sin(a);
    case Op::kCos: return cos(a);
    case Op::kTan: return tan(a);
    case Op::kTanh: return tanh(a);
    case Op::kAtan2: return atan2(a, b);
    case Op::kConstant:
    case Op::kSymbol:
      break;
  }
  return Expr(n);
}
}  // namespace

std::vector<Expr> Substitute(const std::vector<Expr>& exprs, const std::vector<Expr>& from,
                             const std::vector<Expr>& to) {
  if (from.size() != to.size())
    throw std::invalid_argument("Substitute: from and to differ in length");
  std::unordered_map<const Node*, Expr> memo;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!from[i].is_symbol())
      throw std::invalid_argument("Substitute: " + ToString(from[i]) + " is not a symbol");
    memo[from[i].node()] = to[i];
  }
  // Reachable nodes in increasing id order, so operands are rebuilt before their users.
  std::unordered_set<const Node*> seen;
  std::vector<const Node*> stack, order;
  for (const Expr& e : exprs) stack.push_back(e.node());
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second) continue;
    order.push_back(n);
    if (n->a) stack.push_back(n->a);
    if (n->b) stack.push_back(n->b);
  }
  std::sort(order.begin(), order.end(),
            [](const Node* x, const Node* y) { return x->id < y->id; });
  for (const Node* n : order) {
    if (memo.count(n)) continue;
    if (Arity(n->op) == 0) {
      memo.emplace(n, Expr(n));
      continue;
    }
    const Expr a = memo.at(n->a);
    const Expr b = n->b ? memo.at(n->b) : Expr(0.0);
    memo.emplace(n, Rebuild(n, a, b));
  }
  std::vector<Expr> out;
  out.reserve(exprs.size());
  for (const Expr& e : exprs) out.push_back(memo.at(e.node()));
  return out;
}

Expr Substitute(const Expr& e, const std::vector<Expr>& from, const std::vector<Expr>& to) {
  return Substitute(std::vector<Expr>{e}, from, to)[0];
}

std::size_t CountNodes(const std::vector<Expr>& roots) {
  std::unordered_set<const Node*> seen;
  std::vector<const Node*> stack;
  for (const Expr& r : roots) stack.push_back(r.node());
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second) continue;
    if (n->a) stack.push_back(n->a);
    if (n->b) stack.push_back(n->b);
  }
  return seen.size();
}

std::size_t PoolSize() { return Pool::Get().Size(); }

namespace {
void Render(const Node* n, std::ostream& os) {
  Expr e(n);
  switch (n->op) {
    case Op::kConstant: os << n->value; return;
    case Op::kSymbol: os << e.symbol_name(); return;
    case Op::kAdd: os << '('; Render(n->a, os); os << " + "; Render(n->b, os); os << ')'; return;
    case Op::kSub: os << '('; Render(n->a, os); os << " - "; Render(n->b, os); os << ')'; return;
    case Op::kMul: os << '('; Render(n->a, os); os << " * "; Render(n->b, os); os << ')'; return;
    case Op::kDiv: os << '('; Render(n->a, os); os << " / "; Render(n->b, os); os << ')'; return;
    case Op::kNeg: os << "(-"; Render(n->a, os); os << ')'; return;
    case Op::kPowConst: os << "pow("; Render(n->a, os); os << ", " << n->value << ')'; return;
    case Op::kAtan2:
      os << "atan2("; Render(n->a, os); os << ", "; Render(n->b, os); os << ')'; return;
    default: os << OpName(n->op) << '('; Render(n->a, os); os << ')'; return;
  }
}
}  // namespace

std::string ToString(const Expr& e) {
  std::ostringstream os;
  os.precision(17);
  Render(e.node(), os);
  return os.str();
}

std::ostream& operator<<(std::ostream& os, const Expr& e) { return os << ToString(e); }

}  // namespace invoc::core
