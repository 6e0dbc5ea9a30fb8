include: [_common.yaml]
id: living_room_3_t3
ego: {position: [0.5, 3.5], heading_deg: 180}
human: {position: [4.25, 1.0], heading_deg: 270}
instructions:
  clear: "Take the vase and place it on the dresser. After that, pick up the statue and hold on to it."
  medium: "Please set the vase on the dresser; after that, I'd like you to hold the statue."
  vague: "The flower vase should be on the dresser. After that I'll need a small sculpture, so please keep it in hand."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, Dresser]
  - [Pick, Statue]
targets: {Vase: vase_1, Dresser: dresser_1, Statue: statue_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: vase_1
    actions: [[GoToObject, vase_1], [PickupObject, vase_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: vase_1, "on": dresser_1}
  - {object: statue_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
expert_steps: 18
notes: "Place, then hold another (Pick Vase; Put Vase Dresser; Pick Statue); before the ego starts the human moves vase_1 from shelf_1 to tvstand_1."
