include: [_common.yaml]
id: living_room_1_t2
ego: {position: [1.0, 1.25], heading_deg: 0}
human: {position: [4.5, 1.75], heading_deg: 0}
instructions:
  clear: "Pick up the remote control from the sofa and put it on the dresser, then pick up the key chain and put it on the shelf."
  medium: "Could you put the remote from the couch on the dresser and my key chain on the shelf?"
  vague: "Things are all over the place in the living room. The thing for changing channels from the couch should be on the dresser, and I'd like my key ring on the shelf too."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Dresser]
  - [Pick, KeyChain]
  - [Put, KeyChain, Shelf]
targets: {RemoteControl: remotecontrol_1, Dresser: dresser_1, KeyChain: keychain_1, Shelf: shelf_1}
external_agent:
  - trigger: {at_step: 20}
    kind: moved_receptacle
    object: keychain_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: remotecontrol_1, "on": dresser_1}
  - {object: keychain_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 41
notes: "Two placements (Pick RemoteControl; Put RemoteControl Dresser; Pick KeyChain; Put KeyChain Shelf); at ego step 20 the human carries box_1 (with keychain_1) from sidetable_1 to tvstand_1."
