include: [_common.yaml]
id: gen_kitchen_2_t3
ego: {position: [3.5, 2.5], heading_deg: 270}
human: {position: [1.25, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the lettuce and put it on the counter top next to the microwave, then pick up the pot and put it on the dining table."
  medium: "Could you put the lettuce on the counter next to the microwave and the pot on the dining table?"
  vague: "Before I sit down, I'd like the head of salad on the counter next to the microwave and the soup pot on the dining table."
subgoals:
  - [Pick, Lettuce]
  - [Put, Lettuce, CounterTop]
  - [Pick, Pot]
  - [Put, Pot, DiningTable]
targets: {Lettuce: lettuce_1, CounterTop: countertop_1, Pot: pot_1, DiningTable: diningtable_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: pot_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, pot_1], [PickupObject, pot_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: false
goal:
  - {object: lettuce_1, "on": countertop_1}
  - {object: pot_1, "on": diningtable_1}
expert:  # one block per sub-goal
  # [Pick, Lettuce]
  - [[GoToObject, lettuce_1], [PickupObject, lettuce_1]]
  # [Put, Lettuce, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
expert_steps: 15
notes: "Two placements (Pick Lettuce; Put Lettuce CounterTop; Pick Pot; Put Pot DiningTable); after sub-goal 2 the human moves pot_1 from fridge_1 to countertop_2."
