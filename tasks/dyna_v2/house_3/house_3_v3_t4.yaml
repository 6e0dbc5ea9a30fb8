include: [_common.yaml]
id: house_3_v3_t4
ego: {position: [3.0, 3.5], heading_deg: 180}
human: {position: [7.25, 1.25], heading_deg: 0}
instructions:
  clear: "First pick up the remote control and place it in the box in the bedroom. Next, pick up the credit card and place it on the side table next to the shelf in the bedroom."
  medium: "I need the remote control in the box in the bedroom and my credit card on the side table next to the shelf in the bedroom, please."
  vague: "Let's tidy up: the thing for changing channels goes in the box in the bedroom, and my card for paying belongs on the side table next to the shelf in the bedroom."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
  - [Pick, CreditCard]
  - [Put, CreditCard, SideTable]
targets: {RemoteControl: remotecontrol_1, Box: box_2, CreditCard: creditcard_1, SideTable: sidetable_4}
external_agent:
  - trigger: {at_step: 25}
    kind: moved_receptacle
    object: creditcard_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: remotecontrol_1, in: Box}
  - {object: creditcard_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_2], [OpenObject, box_2], [PutObject, box_2]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, SideTable]
  - [[GoToObject, sidetable_4], [PutObject, sidetable_4]]
expert_steps: 145
notes: "Two placements (Pick RemoteControl; Put RemoteControl Box; Pick CreditCard; Put CreditCard SideTable); at ego step 25 the human carries box_1 (with creditcard_1) from sidetable_1 to tvstand_1."
