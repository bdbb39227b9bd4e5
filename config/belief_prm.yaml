# belief_prm.yaml — options of the belief-PRM motion module
# (mptp::motion::BeliefPrmOptions, loaded by motion::loadBeliefPrmOptions).
#
# Every key is optional; the value written here is the default used when the
# key is absent. Unknown keys are rejected. Any key can be overridden on the
# command line of the tools as `--set KEY=VALUE` (dotted for weights, e.g.
# `--set weights.msigma=2`). Units follow REP-103 (m, rad); traces mix m² and
# rad² exactly as the paper's tr(Σ) does.

# ---------------------------------------------------------------------------
# Roadmap (motion::RoadmapOptions; paper §IV-B "Motion Planning").
# ---------------------------------------------------------------------------
# [samples/m²] the paper's d: "an average of d samples per square metre",
# drawn uniformly over the free space of the whole map (where the robot's
# disc, radius + clearance_margin, fits); the samples inside a region are its
# pose instantiations (Table 1 uses 1, 1.5, 2). Default 1.5.
density: 1.5
# [-] not in the paper: a region that no uniform sample fell in (a small one
# at a low d) gets this many samples inside it, so that the task planner can
# go there; 0 leaves it without instantiations. Default 1.
min_region_samples: 1
# [m] nodes closer than this are candidate neighbours. Default 3.0.
connection_radius: 3.0
# [-] at most this many nearest candidates per node (0: no cap). Default 15.
max_neighbours: 15
# [m] distance of the two door-front nodes from each door's centre. Default 0.6.
door_approach: 0.6
# [m] clearance beyond the robot's radius (0.18 m) that samples and edges
# keep from walls, so that paths followed on an uncertain estimate do not graze
# them. With 0 (the paper's roadmap) half of the Monte Carlo runs graze a wall
# whatever the cost mode; with 0.2 the office s -> c3 runs collide 49/75
# times with PETLON cost and 22/75 with MPTP cost (seeds 1-3), and the 1 m
# corridor doors (0.76 m needed) and 2 m cubicle doorways stay passable.
# Default 0.2.
clearance_margin: 0.2
# [-] seed of the roadmap sampler. Default 1.
seed: 1

# ---------------------------------------------------------------------------
# Search (paper Algorithms 1 and 2).
# ---------------------------------------------------------------------------
# greedy: the paper's Algorithm 2 (min-cost neighbour, no revisits) toward every
# goal instantiation; best_first: best-first label search over (node, belief)
# with PSD dominance pruning, never costlier than greedy. Default best_first.
search: best_first
# [m² + rad²] best-first dominance slack ε: a label is pruned if another at
# the same node has g_o <= g + MΣ·ε and Σ_o <= Σ + ε·I (PSD order). 0 is the
# exact PSD dominance, which is intractable on the office roadmaps (tiny
# covariance differences leave almost every label incomparable: 100k labels
# were not enough for s->c3); 0.01 (0.1 m of standard deviation) answers in
# tens of ms, 0.02 (0.14 m) needs a third fewer EKF steps for office c = 6
# with plan costs within 1% either way. The answer is still never costlier than greedy's. The task
# planner uses the same ε for its own state dominance (two states at the same
# roadmap node with the same facts: the one with no larger cost and a
# covariance within ε·I prunes the other), unless told otherwise
# (mptp_plan --dominance-epsilon). Default 0.02.
dominance_epsilon: 0.02
# [labels] best-first label budget per query (the answer reports if reached;
# the best answer found so far, at worst greedy's, is returned). Default 200000.
max_labels: 200000
# [steps] greedy: steps per run before giving up (0: the number of nodes). Default 0.
max_greedy_steps: 0

# ---------------------------------------------------------------------------
# Cost (paper §IV-C "Cost Function", §V-B "Plan Metrics").
# ---------------------------------------------------------------------------
# mptp: Mu·cu + MΣ·cΣ; petlon: Mu·cu; sigma_euclidean: M_euc·c_euc + MΣ·cΣ;
# euclidean: c_euc to the nearest goal instantiation (no motion planning).
# cu = path length [m]; cΣ = Σ tr(Σ) over the path's nodes after the start
# (the start belief is given, so it is not counted; a zero-length answer costs
# 0). Default mptp.
cost_mode: mptp
# [m² + rad²] uncertainty budget on tr(Σ). auto: the world's parameters.eta
# (office 3.0 at the goal node, corridor 0.75 at the door-front node); no value
# there = no budget. A number overrides it. Default auto.
eta: auto
# Whether η is checked on the goal node of region queries (goto_region/room/
# lift). auto: yes unless the world has automatic doors (paper: the office
# checks at cubicle goals, the corridor only in front of doors, where goto_door
# always checks). true / false force it. Default auto.
eta_at_goal: auto
# [-] global seed of the simulated future observations; hashed with the query's
# inputs (start node, belief, target, mode, open doors). Default 1.
observation_seed: 1
# Memoise answers on everything that determines them. Default true.
memoise: true
# [-] the memo's bound in answers: past it the least recently used one is
# dropped (and recomputed, identically, if asked again), so a node serving
# requests for days stays within its memory. An office answer with its path
# and beliefs is a few kB. 0 = no bound. Default 50000.
memo_max_entries: 50000
# Tell the planner that move costs compose (SemanticAttachment::movesCompose):
# a direct goto is never costlier than a detour through a region where
# nothing is done, so the planner skips moves into such transit regions
# (task/transit_pruning.h), e.g. cubicles without a document. Claimed only
# for the petlon and euclidean cost modes, whose answers are exact shortest
# roadmap paths and straight lines. Not for mptp and sigma_euclidean: their
# answers come from a bounded label search with dominance_epsilon and
# per-query observations, and a direct move can cost far more than a detour
# (office, seed 2, s -> c3: 155.6 direct, 101.8 through another region;
# test/unit/task_optimality_labels_test.cpp). false: every move is searched
# in every mode, as POPF does. Default true.
moves_compose: true
weights:
  # [1/m] Mu, weight of the control usage cu (path length). Default 1.0.
  mu: 1.0
  # [1/m] MG, weight of the distance to goal cG: guides greedy's choice of the
  # next node; best-first uses min(MG, Mu)·cG as its admissible heuristic.
  # Default 1.0.
  mg: 1.0
  # [1/(m² + rad²)] MΣ, weight of the uncertainty cost cΣ. 3 makes the MPTP
  # cost of office trips ~1.7x their PETLON cost, the ratio of the paper's
  # Table 1 (c=2: 83.84 vs 47.80 at d=1); MPTP then detours by landmarks
  # (notice board, lounge, coffee machine) where PETLON goes straight. Only at
  # ~10 does s->c3 take the south corridor on some roadmaps. Default 3.0.
  msigma: 3.0
  # [1/m] M_euc, weight of the straight-line distance in sigma_euclidean.
  # Default 1.0.
  meuc: 1.0
