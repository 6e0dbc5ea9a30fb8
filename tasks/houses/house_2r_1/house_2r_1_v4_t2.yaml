include: [_common.yaml]
id: house_2r_1_v4_t2
ego: {position: [4.0, 1.25], heading_deg: 0}
human: {position: [8.75, 3.5], heading_deg: 270}
instructions:
  clear: "Pick up the bowl and put it on the counter top next to the microwave in the kitchen, then pick up the cell phone and keep holding it."
  medium: "Please set the bowl on the counter top next to the microwave in the kitchen; after that, I'd like you to hold my cell phone."
  vague: "The cereal bowl should be on the counter top next to the microwave in the kitchen. After that I'll need something to make calls with, so please keep it in hand."
subgoals:
  - [Pick, Bowl]
  - [Put, Bowl, CounterTop]
  - [Pick, CellPhone]
targets: {Bowl: bowl_1, CounterTop: countertop_2, CellPhone: cellphone_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, coffeetable_1],
              [PutObject, coffeetable_1]]
    seen_in_expert_run: false
goal:
  - {object: bowl_1, "on": CounterTop}
  - {object: cellphone_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Bowl]
  - [[GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
expert_steps: 61
notes: "Place, then hold another (Pick Bowl; Put Bowl CounterTop; Pick CellPhone); after sub-goal 2 the human shifts cellphone_1 a short way, from sofa_1 to coffeetable_1."
