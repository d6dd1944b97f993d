#pragma once
// Internal layout of a compiled Expr, shared by the compiler (function.cpp) and the evaluator
// (function_eval.cpp). Nodes are in pre-order: a node's first argument follows it, and each
// argument's subtree spans `size` nodes, so the next argument starts at child + child.size.
#include <cstdint>
#include <vector>

#include "libfdm/model/daveml_table.h"
#include "libfdm/model/function.h"
#include "libfdm/model/table.h"

namespace sortie {

enum class Op : std::uint8_t {
  kConst,
  kProp,
  kNegProp,
  kTable,
  kProduct,
  kSum,
  kAvg,
  kDifference,
  kMin,
  kMax,
  kQuotient,
  kPow,
  kSqrt,
  kAbs,
  kSign,
  kFloor,
  kCeil,
  kFmod,
  kMod,
  kFraction,
  kInteger,
  kRound,
  kRoundMultiple,
  kExp,
  kLn,
  kLog2,
  kLog10,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kAtan2,
  kToRadians,
  kToDegrees,
  kAnd,
  kOr,
  kNot,
  kLt,
  kLe,
  kGt,
  kGe,
  kEq,
  kNe,
  kIfThen,
  kSwitch,
  kRandom,
  kUrandom,
  kInterpolate1d,
  kRotAlphaLocal,
  kRotBetaLocal,
  kRotGammaLocal,
  kBfToWf,
  kWfToBf,
  kDavemlTable,  // ref: index into ExprProgram::dml_tables; one argument per axis
};

struct Expr::Node {
  Op op = Op::kConst;
  std::uint32_t nargs = 0;
  std::uint32_t size = 1;  // nodes in this subtree, itself included
  std::int32_t ref = -1;   // property slot, table index, or offset into ExprProgram::args
  double c0 = 0.0;         // constant value; random: mean; urandom: half range
  double c1 = 0.0;         // random: stddev; urandom: centre
};

struct ExprProgram {
  std::vector<Expr::Node> nodes;  // root is nodes[0]
  std::vector<Table> tables;
  std::vector<DmlTable> dml_tables;  // DAVE-ML tables (daveml_table.h)
  std::vector<std::uint32_t> args;   // node indices of arguments, for random access
};

// Evaluate the subtree rooted at node `i`.
double eval_node(const ExprProgram& p, std::uint32_t i, const double* v, RngStream& rng);

}  // namespace sortie
