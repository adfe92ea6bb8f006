// Value: a number of the Scene IR, in SI units, either a literal or a small expression known
// only at run time ({top}, the pile top when the op runs; LANGUAGE.md §1), in reverse Polish.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vbox::ir {

/// One step of a run-time expression. Left, Right and Bottom (the BOX bounds) are folded
/// to numbers while building when the BOX is known; they stay symbolic after RESTORE.
struct ValueStep {
  enum Kind { Number, Left, Right, Bottom, Top, Add, Sub, Mul, Div, Negate } kind = Number;
  double number = 0.0; // for Number
};

class Value {
public:
  Value() : Value(0.0) {}
  /// A literal.
  Value(double literal) : steps_{{ValueStep::Number, literal}} {}
  /// An expression; folded to a literal when it has no symbol. Precondition: well formed
  /// (every operator has its operands), as the checker guarantees.
  static Value expression(std::vector<ValueStep> steps);

  /// The literal, if this value is known at compile time.
  std::optional<double> literal() const;
  bool dependsOnTop() const;
  const std::vector<ValueStep> &steps() const { return steps_; }

  /// Infix text for --emit-scene: `5000`, `{top} - 1000`.
  std::string str() const;
  /// Evaluates with the given symbol values (used by tests and by the runtime's mirror).
  double evaluate(double left, double right, double bottom, double top) const;

  friend bool operator==(const Value &, const Value &) = default;

private:
  std::vector<ValueStep> steps_;
};

/// Shortest text that reads back to the same double (`0.05`, `2.9e+09`, `-9.8`).
std::string formatNumber(double value);

} // namespace vbox::ir
