; expect: err_syntax_section.pddl:3:4: expected a section keyword such as :predicates or :durative-action, found 'predicates'
(define (domain d)
  (predicates (p)))
