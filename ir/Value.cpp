// Value: a number of the Scene IR, in SI units, either a literal or a small expression known
// only at run time ({top}, the pile top when the op runs; LANGUAGE.md §1), in reverse Polish.
#include "ir/Value.h"

#include <cassert>
#include <charconv>

namespace vbox::ir {
namespace {

bool isBinary(ValueStep::Kind kind) {
  return kind == ValueStep::Add || kind == ValueStep::Sub || kind == ValueStep::Mul ||
         kind == ValueStep::Div;
}

double apply(ValueStep::Kind kind, double a, double b) {
  switch (kind) {
  case ValueStep::Add: return a + b;
  case ValueStep::Sub: return a - b;
  case ValueStep::Mul: return a * b;
  case ValueStep::Div: return a / b;
  default: assert(false && "not a binary operator"); return 0.0;
  }
}

const char *symbolText(ValueStep::Kind kind) {
  switch (kind) {
  case ValueStep::Left: return "{left}";
  case ValueStep::Right: return "{right}";
  case ValueStep::Bottom: return "{bottom}";
  case ValueStep::Top: return "{top}";
  default: return nullptr;
  }
}

const char *operatorText(ValueStep::Kind kind) {
  switch (kind) {
  case ValueStep::Add: return " + ";
  case ValueStep::Sub: return " - ";
  case ValueStep::Mul: return " * ";
  case ValueStep::Div: return " / ";
  default: return nullptr;
  }
}

} // namespace

std::string formatNumber(double value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

Value Value::expression(std::vector<ValueStep> steps) {
  // Constant-fold: a stack of partial values, each either a number or symbolic steps.
  struct Partial {
    std::vector<ValueStep> steps;
    bool constant() const { return steps.size() == 1 && steps[0].kind == ValueStep::Number; }
  };
  std::vector<Partial> stack;
  for (const ValueStep &step : steps) {
    if (step.kind == ValueStep::Negate) {
      assert(!stack.empty());
      Partial &top = stack.back();
      if (top.constant())
        top.steps[0].number = -top.steps[0].number;
      else
        top.steps.push_back(step);
    } else if (isBinary(step.kind)) {
      assert(stack.size() >= 2);
      Partial rhs = std::move(stack.back());
      stack.pop_back();
      Partial &lhs = stack.back();
      if (lhs.constant() && rhs.constant()) {
        lhs.steps[0].number = apply(step.kind, lhs.steps[0].number, rhs.steps[0].number);
      } else {
        lhs.steps.insert(lhs.steps.end(), rhs.steps.begin(), rhs.steps.end());
        lhs.steps.push_back(step);
      }
    } else {
      stack.push_back(Partial{{step}});
    }
  }
  assert(stack.size() == 1 && "malformed expression");
  Value value;
  value.steps_ = std::move(stack.back().steps);
  return value;
}

std::optional<double> Value::literal() const {
  if (steps_.size() == 1 && steps_[0].kind == ValueStep::Number)
    return steps_[0].number;
  return std::nullopt;
}

bool Value::dependsOnTop() const {
  for (const ValueStep &step : steps_)
    if (step.kind == ValueStep::Top)
      return true;
  return false;
}

std::string Value::str() const {
  // Rebuild infix with parentheses only around compound operands of * and /, and around
  // the right operand of - when it is compound.
  struct Text {
    std::string text;
    bool compound = false;
  };
  std::vector<Text> stack;
  for (const ValueStep &step : steps_) {
    if (step.kind == ValueStep::Number) {
      stack.push_back({formatNumber(step.number), false});
    } else if (const char *symbol = symbolText(step.kind)) {
      stack.push_back({symbol, false});
    } else if (step.kind == ValueStep::Negate) {
      Text &top = stack.back();
      top.text = top.compound ? "-(" + top.text + ")" : "-" + top.text;
    } else {
      Text rhs = std::move(stack.back());
      stack.pop_back();
      Text &lhs = stack.back();
      const bool tight = step.kind == ValueStep::Mul || step.kind == ValueStep::Div;
      auto wrap = [](const Text &t) { return "(" + t.text + ")"; };
      const std::string left = tight && lhs.compound ? wrap(lhs) : lhs.text;
      const std::string right =
          (tight || step.kind == ValueStep::Sub) && rhs.compound ? wrap(rhs) : rhs.text;
      lhs.text = left + operatorText(step.kind) + right;
      lhs.compound = true;
    }
  }
  return stack.empty() ? std::string() : stack.back().text;
}

double Value::evaluate(double left, double right, double bottom, double top) const {
  std::vector<double> stack;
  for (const ValueStep &step : steps_) {
    switch (step.kind) {
    case ValueStep::Number: stack.push_back(step.number); break;
    case ValueStep::Left: stack.push_back(left); break;
    case ValueStep::Right: stack.push_back(right); break;
    case ValueStep::Bottom: stack.push_back(bottom); break;
    case ValueStep::Top: stack.push_back(top); break;
    case ValueStep::Negate: stack.back() = -stack.back(); break;
    default: {
      const double rhs = stack.back();
      stack.pop_back();
      stack.back() = apply(step.kind, stack.back(), rhs);
    }
    }
  }
  return stack.back();
}

} // namespace vbox::ir
