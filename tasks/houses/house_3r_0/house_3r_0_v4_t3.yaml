include: [_common.yaml]
id: house_3r_0_v4_t3
ego: {position: [1.75, 0.75], heading_deg: 270}
human: {position: [3.25, 10.0], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the refrigerator in the kitchen, pick up the butter knife, put it on the dresser next to the ottoman in the living room, and then close the cabinet."
  medium: "Please take the butter knife from the cabinet next to the fridge in the kitchen to the dresser next to the ottoman in the living room, and close the cabinet behind you."
  vague: "I need the little knife for butter out of the cabinet next to the fridge in the kitchen and on the dresser next to the ottoman in the living room. Please shut the cabinet when you're done."
subgoals:
  - [Open, Cabinet]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Dresser]
  - [Close, Cabinet]
targets: {ButterKnife: butterknife_1, Cabinet: cabinet_2, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: butterknife_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, butterknife_1],
              [PickupObject, butterknife_1], [GoToObject, cabinet_2], [CloseObject, cabinet_2],
              [GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, "on": Dresser}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 146
notes: "Take out of a closed receptacle, close it (Open Cabinet; Pick ButterKnife; Put ButterKnife Dresser; Close Cabinet); before the ego starts the human carries butterknife_1 from cabinet_2 in the kitchen to coffeetable_1 in the living room."
