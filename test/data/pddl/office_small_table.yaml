# Fixed costs for office_small.pddl (hand-made; not generated).
costs:
  s:  {c1: 10, c2: 20, l: 30}
  c1: {c2: 5, l: 15}
  c2: {l: 12}
bounds:
  s:  {c1: 0.5, c2: 0.7, l: 1.0}
  c1: {c2: 0.2, l: 0.4}
  c2: {l: 0.3}
symmetric: true
