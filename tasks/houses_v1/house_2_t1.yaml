id: house_2_t1
benchmark_version: 1
scene: house_2
category: house
ego: {position: [2.0, 3.0], heading_deg: 180}
human: {position: [7.25, 1.25], heading_deg: 270}
instructions:
  clear: "Pick up the knife and put it on the dresser."
  medium: "The knife belongs on the dresser; could you take care of that?"
  vague: "The sharp knife never seems to end up on the dresser, where it belongs."
subgoals:
  - [Pick, Knife]
  - [Put, Knife, Dresser]
targets: {Knife: knife_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: knife_1
    actions: [[GoToObject, knife_1], [PickupObject, knife_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: knife_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 48
notes: "Pick and place (Pick Knife; Put Knife Dresser); before the ego starts the human carries knife_1 from countertop_3 in the kitchen to sidetable_2 in the living room."
