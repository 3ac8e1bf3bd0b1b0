// The numeric value of one operation on its operand values: shared by the graph walker
// (core::Evaluate) and the tape interpreter (core::Function), so both compute the same thing.
// Internal to core/.
#ifndef INVOC_CORE_OP_APPLY_H_
#define INVOC_CORE_OP_APPLY_H_

#include <cmath>

#include "core/expr.h"

namespace invoc::core::internal {

/// Value of a non-leaf operation with operand values a (and b); c is the constant exponent of
/// kPowConst. Leaves give 0 (they are never applied).
inline double ApplyOp(Op op, double a, double b, double c) {
  switch (op) {
    case Op::kAdd: return a + b;
    case Op::kSub: return a - b;
    case Op::kMul: return a * b;
    case Op::kDiv: return a / b;
    case Op::kNeg: return -a;
    case Op::kSquare: return a * a;
    case Op::kSqrt: return std::sqrt(a);
    case Op::kPowConst: return std::pow(a, c);
    case Op::kExp: return std::exp(a);
    case Op::kLog: return std::log(a);
    case Op::kSin: return std::sin(a);
    case Op::kCos: return std::cos(a);
    case Op::kTan: return std::tan(a);
    case Op::kTanh: return std::tanh(a);
    case Op::kAtan2: return std::atan2(a, b);
    case Op::kConstant:
    case Op::kSymbol:
      break;
  }
  return 0.0;
}

}  // namespace invoc::core::internal

#endif  // INVOC_CORE_OP_APPLY_H_
