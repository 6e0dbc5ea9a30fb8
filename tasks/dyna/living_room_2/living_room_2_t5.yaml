include: [_common.yaml]
id: living_room_2_t5
ego: {position: [5.75, 3.5], heading_deg: 0}
human: {position: [2.0, 4.75], heading_deg: 270}
instructions:
  clear: "Pick up the cell phone and put it on the sofa."
  medium: "Please move my cell phone over to the sofa."
  vague: "I can never find my phone when I need it. It should live on the couch."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Sofa]
targets: {CellPhone: cellphone_1, Sofa: sofa_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, "on": sofa_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
expert_steps: 40
notes: "Pick and place (Pick CellPhone; Put CellPhone Sofa); before the ego starts the human shuts cellphone_1 away in box_1 (from tvstand_1)."
