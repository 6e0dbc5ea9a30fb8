include: [_common.yaml]
id: house_6r_2_v4_t2
ego: {position: [5.75, 0.5], heading_deg: 0}
human: {position: [4.25, 8.0], heading_deg: 0}
instructions:
  clear: "Take the bread and place it on the dresser next to the house plant in the bedroom. After that, pick up the cup and hold on to it."
  medium: "Could you put the bread on the dresser next to the house plant in the bedroom and then grab my cup for me?"
  vague: "The loaf should be on the dresser next to the house plant in the bedroom. After that I'll need something to drink from, so please keep it in hand."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Dresser]
  - [Pick, Cup]
targets: {Bread: bread_1, Dresser: dresser_2, Cup: cup_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: cup_1
    actions: [[GoToObject, cup_1], [PickupObject, cup_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: false
goal:
  - {object: bread_1, "on": Dresser}
  - {object: cup_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Dresser]
  - [[GoToObject, dresser_2], [PutObject, dresser_2]]
  # [Pick, Cup]
  - [[GoToObject, cup_1], [PickupObject, cup_1]]
expert_steps: 117
notes: "Place, then hold another (Pick Bread; Put Bread Dresser; Pick Cup); after sub-goal 1 the human shifts cup_1 a short way, from coffeemachine_1 to countertop_2."
