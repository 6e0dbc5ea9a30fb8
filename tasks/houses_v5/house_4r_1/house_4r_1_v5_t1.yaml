include: [_common.yaml]
id: house_4r_1_v5_t1
ego: {position: [2.25, 3.0], heading_deg: 180}
human: {position: [1.75, 6.75], heading_deg: 180}
instructions:
  clear: "Pick up the apple and put it on the coffee table, then pick up the remote control and keep holding it."
  medium: "Could you put the apple on the coffee table and then grab the remote control for me?"
  vague: "The fruit I bought should be on the coffee table. After that I'll need something to change the channels with, so please keep it in hand."
subgoals:
  - [Pick, Apple]
  - [Put, Apple, CoffeeTable]
  - [Pick, RemoteControl]
targets: {Apple: apple_1, CoffeeTable: coffeetable_1, RemoteControl: remotecontrol_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, countertop_2],
              [PutObject, countertop_2]]
    seen_in_expert_run: false
goal:
  - {object: apple_1, "on": coffeetable_1}
  - {object: remotecontrol_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Apple]
  - [[GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
expert_steps: 110
notes: "Place, then hold another (Pick Apple; Put Apple CoffeeTable; Pick RemoteControl); before the ego starts the human carries remotecontrol_1 from sofa_1 in the living room to countertop_2 in the kitchen."
