id: smoke_bedroom
benchmark_version: 1
scene: bedroom_1
category: bedroom
ego: {position: [0.75, 0.75], heading_deg: 270}
human: {position: [4.0, 2.75], heading_deg: 0}
instructions:
  clear: "Take the key chain and put it on the bed."
  medium: "Could you put my key chain on the bed?"
  vague: "Could you make sure there's something to keep my keys together on the bed?"
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, Bed]
targets: {KeyChain: keychain_1, Bed: bed_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: keychain_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 35
notes: "Pick and place (Pick KeyChain; Put KeyChain Bed); before the ego starts the human shuts keychain_1 away in box_1 (from dresser_1)."
