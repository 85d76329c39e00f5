# A spec an FM might return for a goal the Kitchen cannot meet: each coffee
# also needs milk, but no role asks for a milk source. Every role grounds, and
# the planner finds that nothing provides milk: a planning failure
# (trial_planning_failure.test).
goal_text: >-
  Prepare and serve one coffee with milk and one soup for each of two people.
  Make each coffee using coffee, water and milk and stir it before serving.
  Serve each soup bowl with its own suitable eating utensil.

roles:
  - id: coffee_cup
    categories: [cup, mug]
    cardinality: 2
    unary: [OPEN_CAVITY]
  - id: soup_bowl
    categories: [bowl]
    cardinality: 2
    unary:
      - predicate: OPEN_CAVITY
        params: {min_opening: 0.10}
  - id: stirrer
    categories: [stirrer, spoon]
    unary: [ELONGATED_OBJECT]
  - id: eating_utensil
    categories: [spoon]
    cardinality: 2
    unary: [ELONGATED_OBJECT]
  - id: coffee_source
    categories: [coffee jar]
  - id: water_source
    categories: [pitcher]
  - id: soup_source
    categories: [pot]

relations:
  # One stirrer serves both cups.
  - {role_a: stirrer, role_b: coffee_cup, predicate: INSERTABLE_IN, pairing: all_instances}
  - {role_a: stirrer, role_b: coffee_cup, predicate: REACHES_BOTTOM, pairing: all_instances}
  # Each soup bowl gets its own utensil that fits it.
  - {role_a: eating_utensil, role_b: soup_bowl, predicate: INSERTABLE_IN, pairing: per_instance}
  - {role_a: eating_utensil, role_b: soup_bowl, predicate: REACHES_BOTTOM, pairing: per_instance}

constraints:
  - {kind: distinct, roles: [stirrer, eating_utensil]}

constants: [coffee, water, milk, soup, person_1, person_2]

goals:
  - {predicate: contains, args: [coffee_cup, coffee]}
  - {predicate: contains, args: [coffee_cup, water]}
  - {predicate: contains, args: [coffee_cup, milk]}
  - {predicate: stirred, args: [coffee_cup]}
  - {predicate: contains, args: [soup_bowl, soup]}
  - {predicate: utensil_in, args: [eating_utensil, soup_bowl]}
  - {predicate: served, args: [coffee_cup#1, person_1]}
  - {predicate: served, args: [coffee_cup#2, person_2]}
  - {predicate: served, args: [soup_bowl#1, person_1]}
  - {predicate: served, args: [soup_bowl#2, person_2]}

vocabulary: [cup, mug, bowl, spoon, stirrer, coffee jar, pitcher, pot]
region_order: [D1, D2, C1, C2, B1]
