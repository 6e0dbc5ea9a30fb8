include: [_common.yaml]
id: house_3r_2_v5_t1
ego: {position: [0.5, 4.25], heading_deg: 0}
human: {position: [2.75, 8.25], heading_deg: 270}
instructions:
  clear: "First pick up the remote control and place it on the coffee table. Next, pick up the plate and place it in the cabinet next to the coffee machine in the kitchen."
  medium: "I need the remote on the coffee table and the plate in the cabinet next to the coffee machine in the kitchen, please."
  vague: "Before I sit down, I'd like the thing for changing channels on the coffee table and the dinner plate in the cabinet next to the coffee maker in the kitchen."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, CoffeeTable]
  - [Pick, Plate]
  - [Put, Plate, Cabinet]
targets: {RemoteControl: remotecontrol_1, CoffeeTable: coffeetable_1, Plate: plate_1, Cabinet: cabinet_2}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: remotecontrol_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, remotecontrol_1],
              [PickupObject, remotecontrol_1], [GoToObject, cabinet_1], [CloseObject, cabinet_1],
              [GoToObject, chair_1], [PutObject, chair_1]]
    seen_in_expert_run: true
goal:
  - {object: remotecontrol_1, "on": coffeetable_1}
  - {object: plate_1, in: Cabinet}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [PutObject, cabinet_2]]
expert_steps: 149
notes: "Two placements (Pick RemoteControl; Put RemoteControl CoffeeTable; Pick Plate; Put Plate Cabinet); before the ego starts the human carries remotecontrol_1 from cabinet_1 in the living room to chair_1 in the bedroom."
