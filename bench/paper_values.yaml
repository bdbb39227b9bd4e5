# The paper's values that docs/results.md compares with (scripts/results_page.py).
# Source: ../shared/reference/mptp-paper.tex (MPTP: Motion-Planning-aware Task
# Planning for Navigation in Belief Space), section "Implementation and
# Experimental Results" (V). Every value carries where the paper states it.
# Times in s, lengths in m, costs as the paper reports them.
claims:
  - id: 1
    title: "Validation: the Euclidean plan re-costed is about 3.3x the sigma-Euclidean plan"
    ref: "§V-C Office domain, Validation (c3, c4, c6, c9)"
    euclid_recost: 298.84
    sigma_cost: 90.89
    ratio: 3.29          # 298.84 / 90.89; the text: "improved by a factor of 3"
  - id: 2
    title: "MPTP cost routes by the landmarks, PETLON cost takes the shortest route"
    ref: "§V-C Validation, Fig. BSP (office s -> c3); §V-D, Fig. BSP2 (corridor r1 -> r2, r3)"
  - id: 3
    title: "Corridor Monte Carlo: collisions in 80 % of runs with PETLON cost, 8 % with MPTP cost"
    ref: "§V-D Validation and Scalability, Fig. BSP2 (20 of 25 against 2 of 25)"
    petlon_rate: 0.80
    mptp_rate: 0.08
  - id: 4
    title: "Table 1: time grows with d and c; MPTP cost at d = 1, c = 6 has no plan under eta"
    ref: "§V-C Scalability, Table 1"
    # The paper's two budgets: §V-B "Cost Function" fixes eta = 3 m^2 for the
    # office; Table 1's caption and the text say the "-" cell violates eta < 1.
    eta_text: 3
    eta_caption: 1
  - id: 5
    title: "Plan quality changes with d"
    ref: "§V-C Scalability, Table 1 (costs per d)"
    # The text: "The plan quality is increased with increase in d, but at the
    # expense of exponentially increasing computation time"; Table 1's costs
    # rise with d. The page tests that the cost changes beyond the seeds' spread.
  - id: 6
    title: "Plan length against planning time, PETLON cost, d = 1.5: c = 6 in about 7 s for about 150 m"
    ref: "§V-C Scalability, Fig. scale"
    c6_time: 7.10        # Table 1, PETLON cost, d = 1.5, c = 6 (the text: "about 7 (+-0.34) seconds")
    c6_length: 150
  - id: 7
    title: "Willow: PETLON cost 3.69 s and 53.94 m for k = 2, against about 15 s for PETLON itself; time against k"
    ref: "§V-C Scalability, Fig. willow"
    k2_time: 3.69
    k2_length: 53.94
    petlon_k2_time: 15   # Lo et al. 2018, as the paper quotes it (37 m in their larger world);
                         # the paper: "MPTP with PETLON cost is almost three faster"
    k4_time: 25
  - id: 8
    title: "Anytime: valid plans under 1-4 s bounds, the optimum (78.63 m) at 4 s"
    # The anytime paragraph names no cost mode; PETLON cost is inferred from the
    # Willow paragraph before it.
    ref: "§V-C Scalability, Fig. anytime (Willow, k = 3)"
    optimum_length: 78.63
    optimum_bound: 4
  - id: 9
    title: "Corridor: time exponential in |R|, and |R| = 9 feasible"
    ref: "§V-D Validation and Scalability, Fig. planning_time (under 3 minutes for |R| = 9)"
    r9_time_max: 180
  - id: 10
    title: "Doors: time against the number of door-connected rooms"
    # No direction is stated in the text ("The overall planning time is seen in
    # Fig. roomDomainScale"); its axis counts rooms connected by doors.
    ref: "§V-D, Fig. roomDomainScale (7 rooms, five cases, 25 trials each)"
  - id: 11
    title: "Execution times 140, 366 and 665 s for c = 2, 4 and 6"
    ref: "§V-C, execution in Gazebo (140.21 +- 3.11, 366.40 +- 4.99, 664.71 +- 16.28 s)"
    c2: 140.21
    c4: 366.40
    c6: 664.71
# Table 1 (§V-C): time [s] and cost per (cost mode, d, c); null = "-" (no plan under eta).
table1:
  mptp:
    "1":   {2: [1.34, 83.84], 4: [2.24, 90.27], 6: null}
    "1.5": {2: [3.41, 88.18], 4: [7.16, 101.01], 6: [14.04, 237.59]}
    "2":   {2: [9.11, 92.32], 4: [28.48, 126.96], 6: [46.15, 260.092]}
  petlon:
    "1":   {2: [0.47, 47.80], 4: [0.77, 84.88], 6: [1.77, 161.47]}
    "1.5": {2: [3.17, 55.77], 4: [4.91, 95.74], 6: [7.10, 174.90]}
    "2":   {2: [6.08, 56.19], 4: [9.86, 95.77], 6: [15.14, 181.06]}
