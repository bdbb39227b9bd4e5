; expect: err_syntax_bad_char.pddl:3:19: unexpected character '{', expected a name, a number, '(' or ')'
(define (domain d)
  (:predicates (p {x})))
