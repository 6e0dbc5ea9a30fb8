include: [_common.yaml]
id: bedroom_1_t4
ego: {position: [2.5, 1.25], heading_deg: 270}
human: {position: [3.0, 3.25], heading_deg: 90}
instructions:
  clear: "Take the cell phone and place it on the dresser. After that, pick up the key chain and hold on to it."
  medium: "Could you put the cell phone on the dresser and then grab the key chain for me?"
  vague: "My phone should be on the dresser. After that I'll need something to keep my keys together, so please keep it in hand."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Dresser]
  - [Pick, KeyChain]
targets: {CellPhone: cellphone_1, Dresser: dresser_1, KeyChain: keychain_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, "on": dresser_1}
  - {object: keychain_1, held: true}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
expert_steps: 38
notes: "Place, then hold another (Pick CellPhone; Put CellPhone Dresser; Pick KeyChain); before the ego starts the human shuts keychain_1 away in box_1 (from dresser_1)."
