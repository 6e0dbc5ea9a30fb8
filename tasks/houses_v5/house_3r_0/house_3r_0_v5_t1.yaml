include: [_common.yaml]
id: house_3r_0_v5_t1
ego: {position: [2.5, 1.25], heading_deg: 90}
human: {position: [3.75, 10.25], heading_deg: 0}
instructions:
  clear: "First pick up the remote control and place it on the side table next to the sofa in the living room. Next, pick up the newspaper and place it on the sofa."
  medium: "Could you put the remote on the side table next to the couch in the living room and the newspaper on the couch?"
  vague: "Before I sit down, I'd like the thing for changing channels on the side table next to the sofa in the living room and today's paper on the sofa."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, SideTable]
  - [Pick, Newspaper]
  - [Put, Newspaper, Sofa]
targets: {RemoteControl: remotecontrol_1, SideTable: sidetable_1, Newspaper: newspaper_1, Sofa: sofa_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: newspaper_1
    actions: [[GoToObject, newspaper_1], [PickupObject, newspaper_1], [GoToObject, dresser_2],
              [PutObject, dresser_2]]
    seen_in_expert_run: true
goal:
  - {object: remotecontrol_1, "on": SideTable}
  - {object: newspaper_1, "on": sofa_1}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
expert_steps: 109
notes: "Two placements (Pick RemoteControl; Put RemoteControl SideTable; Pick Newspaper; Put Newspaper Sofa); before the ego starts the human carries newspaper_1 from shelf_1 in the living room to dresser_2 in the bedroom."
