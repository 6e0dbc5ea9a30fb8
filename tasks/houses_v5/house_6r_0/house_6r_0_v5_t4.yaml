include: [_common.yaml]
id: house_6r_0_v5_t4
ego: {position: [2.5, 2.5], heading_deg: 90}
human: {position: [3.0, 8.5], heading_deg: 0}
instructions:
  clear: "Pick up the pot and put it on the counter top next to the microwave in the kitchen, then pick up the butter knife and keep holding it."
  medium: "Could you put the pot on the counter next to the microwave in the kitchen and then grab the butter knife for me?"
  vague: "Once the soup pot is on the counter next to the microwave in the kitchen, could you hold on to something to spread butter with for me?"
subgoals:
  - [Pick, Pot]
  - [Put, Pot, CounterTop]
  - [Pick, ButterKnife]
targets: {Pot: pot_1, CounterTop: countertop_2, ButterKnife: butterknife_1}
external_agent:
  - trigger: {at_step: 22}
    kind: moved_receptacle
    object: butterknife_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, plate_1], [PickupObject, plate_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, "on": CounterTop}
  - {object: butterknife_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
expert_steps: 46
notes: "Place, then hold another (Pick Pot; Put Pot CounterTop; Pick ButterKnife); at ego step 22 the human carries plate_1 (with butterknife_1) from fridge_1 to shelf_2."
