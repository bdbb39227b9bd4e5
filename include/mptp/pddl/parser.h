/**
 * @file parser.h
 * @brief Parser and checker for PDDL 2.1 as temporal planners use it.
 *
 * Supported requirements: :strips, :typing, :negative-preconditions,
 * :equality, :durative-actions, :duration-inequalities, :fluents,
 * :numeric-fluents. Supported constructs: classical :action and
 * :durative-action (at start / over all / at end), type hierarchies and
 * (either ...), constants and objects, numeric init values (= (f a) 3),
 * assign / increase / decrease / scale-up / scale-down over + - * / and
 * ?duration, goals with and / not / comparisons, :metric minimize|maximize
 * including total-time.
 *
 * Everything else (e.g. :derived-predicates, forall, when, or, timed initial
 * literals, continuous effects) is rejected by name with its position. Every
 * error reads "file:line:column: <what> ..." and says what was expected and
 * what was found; undefined predicates, functions, types, objects, variables,
 * arity and type mismatches and duplicate definitions are reported the same way.
 *
 * Leniencies: what the published IPC temporal domains (2002-2008) write and
 * VAL accepts, though the BNF does not, is read with a warning
 * ("file:line:column: ...", in Domain::warnings / Problem::warnings):
 * - a 0-ary function written without parentheses as a term or effect head,
 *   `(increase total-fuel-used 1)`, read as (total-fuel-used);
 * - a supertype in :types that is never declared itself,
 *   `(:types depot market - place)`, read as declared with parent object;
 * - '-' written against the type in a typed list, `?g -goods`, read as `- goods`;
 * - a type declared more than once with different parents, read as a subtype
 *   of each (multiple inheritance; "object" is dropped when another parent
 *   is given);
 * - problem :objects repeating a domain constant with the same type (the
 *   repetition is dropped; with a different type it stays an error).
 * Undefined types elsewhere (parameters, constants, objects) stay errors.
 *
 * Implemented in src/pddl/: domain_parser.cpp (parseDomain, loadDomain),
 * problem_parser.cpp (parseProblem, loadProblem) and parser_common.cpp (the
 * shared parser machinery of parser_common.h, and isSupportedRequirement).
 */
#ifndef MPTP_PDDL_PARSER_H
#define MPTP_PDDL_PARSER_H

#include <string>

#include "mptp/common/status.h"
#include "mptp/pddl/ast.h"

namespace mptp {
namespace pddl {

/// @brief Parses and checks a domain. `file` names the source in errors.
Result<Domain> parseDomain(const std::string& text, const std::string& file);

/// @brief Parses a problem and checks it against `domain`.
Result<Problem> parseProblem(const std::string& text, const std::string& file,
                             const Domain& domain);

/// @brief Reads and parses a domain file (errors carry the path as given).
Result<Domain> loadDomain(const std::string& path);

/// @brief Reads and parses a problem file against `domain`.
Result<Problem> loadProblem(const std::string& path, const Domain& domain);

/// @brief True if the requirement flag (e.g. ":typing") is in the supported set.
bool isSupportedRequirement(const std::string& requirement);

}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_PARSER_H
