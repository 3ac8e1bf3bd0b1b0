// Scalar symbolic expressions: a hash-consed DAG with constant folding.
//
// An `Expr` is a cheap handle (one pointer) to an immutable node. Nodes live in a process-wide pool
// and are never freed: the compiler builds a few thousand of them per problem, once. Structurally
// equal expressions are the same node (hash-consing), so `a + b` built twice is one node, and
// commutative operations are stored with their operands in a canonical order (by node id), so
// `a * b` and `b * a` are one node too. Node ids grow with creation time and every node's operands
// are created before it, so sorting nodes by id is a topological order; the differentiation and
// compilation passes rely on this.
//
// Building expressions is thread-safe (the pool is locked), but it is set-up work: numeric
// evaluation goes through a compiled `Function` (function.h), never through this graph.
#ifndef INVOC_CORE_EXPR_H_
#define INVOC_CORE_EXPR_H_

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace invoc::core {

/// The operations of the expression graph. kPowConst has a constant exponent stored in the node.
enum class Op : std::uint8_t {
  kConstant,
  kSymbol,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kNeg,
  kSquare,
  kSqrt,
  kPowConst,
  kExp,
  kLog,
  kSin,
  kCos,
  kTan,
  kTanh,
  kAtan2,
};

/// Number of operands (0, 1 or 2) of an operation.
int Arity(Op op);
/// Short name of an operation ("add", "sin", ...), for printing and tape dumps.
const char* OpName(Op op);

/// One node of the DAG. `value` is the constant (kConstant) or the exponent (kPowConst).
struct Node {
  Op op;
  std::uint32_t id;   ///< creation order; operands always have smaller ids
  double value;       ///< constant value or exponent
  const Node* a;      ///< first operand or nullptr
  const Node* b;      ///< second operand or nullptr
};

/// A handle to a node. Default-constructed, it is the constant 0.
class Expr {
 public:
  Expr();
  Expr(double value);  // NOLINT: implicit, so that `2.0 * x` reads as maths
  Expr(int value) : Expr(static_cast<double>(value)) {}  // NOLINT
  explicit Expr(const Node* node) : node_(node) {}

  /// A new independent symbol. Two symbols are never the same node, whatever their names.
  static Expr Symbol(const std::string& name);
  /// `n` new symbols named name_0 ... name_{n-1}.
  static std::vector<Expr> Symbols(const std::string& name, int n);

  const Node* node() const { return node_; }
  Op op() const { return node_->op; }
  std::uint32_t id() const { return node_->id; }
  bool is_constant() const { return node_->op == Op::kConstant; }
  bool is_symbol() const { return node_->op == Op::kSymbol; }
  /// True when this is the constant `v` (exactly).
  bool is_constant(double v) const { return is_constant() && node_->value == v; }
  bool is_zero() const { return is_constant(0.0); }
  /// The value of a constant node; throws std::logic_error for other nodes.
  double constant_value() const;
  /// The name of a symbol node; throws std::logic_error for other nodes.
  const std::string& symbol_name() const;
  Expr operand(int i) const { return Expr(i == 0 ? node_->a : node_->b); }

  Expr& operator+=(const Expr& o);
  Expr& operator-=(const Expr& o);
  Expr& operator*=(const Expr& o);
  Expr& operator/=(const Expr& o);

  /// Structural identity: the same node. (Hash-consing makes this structural equality.)
  bool same(const Expr& o) const { return node_ == o.node_; }

 private:
  const Node* node_;
};

Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);
inline Expr operator+(const Expr& a) { return a; }

Expr square(const Expr& a);
Expr sqrt(const Expr& a);
/// a^p for a constant exponent p.
Expr pow(const Expr& a, double p);
Expr exp(const Expr& a);
Expr log(const Expr& a);
Expr sin(const Expr& a);
Expr cos(const Expr& a);
Expr tan(const Expr& a);
Expr tanh(const Expr& a);
Expr atan2(const Expr& y, const Expr& x);

/// Smooth |a|: sqrt(a² + eps²) − eps, exact 0 at a = 0, C∞, within eps of |a|.
Expr smooth_abs(const Expr& a, double eps);
/// Smooth max(a, b): (a + b + sqrt((a − b)² + eps²)) / 2, within eps/2 of max(a, b).
Expr smooth_max(const Expr& a, const Expr& b, double eps);

/// Evaluates an expression for given symbol values (symbols looked up by node id) by walking the
/// graph. Slow; for tests and one-off checks. Throws std::invalid_argument for a missing symbol.
double Evaluate(const Expr& e, const std::vector<Expr>& symbols, const std::vector<double>& values);

/// The expressions with every occurrence of from[i] (a symbol) replaced by to[i]; shared
/// subexpressions are rebuilt once. Throws std::invalid_argument if a `from` entry is no symbol.
std::vector<Expr> Substitute(const std::vector<Expr>& exprs, const std::vector<Expr>& from,
                             const std::vector<Expr>& to);
Expr Substitute(const Expr& e, const std::vector<Expr>& from, const std::vector<Expr>& to);

/// Number of distinct nodes reachable from the given expressions (shared nodes counted once).
std::size_t CountNodes(const std::vector<Expr>& roots);
/// Total number of nodes in the process-wide pool.
std::size_t PoolSize();

/// Infix rendering, for messages and tests.
std::string ToString(const Expr& e);
std::ostream& operator<<(std::ostream& os, const Expr& e);

}  // namespace invoc::core

#endif  // INVOC_CORE_EXPR_H_
