"""Schema structured learning (chapter 6): action schemas over classes of controllers, P(success)
by k nearest neighbours, P* (eq. 6.14), the sample-based learner of Table 6.2 with greedy, random
and curiosity exploration (chapter 8), its experience file, the flat SARSA(lambda) learner of
section 6.1 and the shared tabular code. See README.md in this folder.

Modules, in the order data flows:
    state           abstract states (eq. 6.18-6.22) and the underlying state the learner keeps
    instantiation   templates of an abstract action and the actions drawn from them (eq. 6.6)
    schema          the abstract schema <S', A', pi', T'> (eq. 6.1, 7.22-7.26)
    outcome         the value of one action (section 7.2.3)
    knn             P(success | s, c, a) by k nearest neighbours (section 7.2.3)
    pstar           P*(a | s, c), eq. 6.14, memoised
    samples         the sample D of each class (section 6.4, Table 6.2)
    exploration     greedy, random and curiosity (eq. 8.1) choice
    process         what the learner runs actions on
    experience      the per-trial record and experience.jsonl
    learner         Table 6.2
    tabular         Q tables, traces, SARSA(lambda) and Q-learning backups
    flat            the flat SARSA(lambda) learner of section 6.1
    synthetic       a process with a known success landscape
    compare         trials to threshold of the learners on it
    view            estimated success over two parameters: contour plot and table
"""
