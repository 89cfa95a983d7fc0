# The attacker's action selection of chapter 5 (docs/traceability_chapter5.md).
fourlegs_add_test(action_selection_test PREFIX action_selection LABEL unit SOURCES action_selection_test.cpp
  LINK fourlegs_skills)
