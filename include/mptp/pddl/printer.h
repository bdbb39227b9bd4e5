/**
 * @file printer.h
 * @brief Prints a Domain or Problem as PDDL text that parses back to an equal AST.
 */
#ifndef MPTP_PDDL_PRINTER_H
#define MPTP_PDDL_PRINTER_H

#include <string>

#include "mptp/pddl/ast.h"

namespace mptp {
namespace pddl {

/// @brief PDDL text of a domain.
std::string printDomain(const Domain& domain);
/// @brief PDDL text of a problem.
std::string printProblem(const Problem& problem);
/// @brief "(name a b)" of an atom or function head.
std::string printAtom(const AtomicFormula& atom);
/// @brief PDDL text of a numeric expression.
std::string printExpression(const Expression& e);
/// @brief PDDL text of a condition.
std::string printCondition(const Condition& c);
/// @brief Prints a number so that it parses back to the same double.
std::string printNumber(double v);

}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_PRINTER_H
