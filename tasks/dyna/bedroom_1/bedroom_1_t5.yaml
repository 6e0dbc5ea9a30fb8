include: [_common.yaml]
id: bedroom_1_t5
ego: {position: [2.0, 0.75], heading_deg: 0}
human: {position: [3.5, 3.0], heading_deg: 270}
instructions:
  clear: "Pick up the laptop and put it on the chair, then pick up the key chain and put it on the bed."
  medium: "I need my laptop on the chair and my key chain on the bed, please."
  vague: "Before I sit down, I'd like my computer on the chair and my key ring on the bed."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, Chair]
  - [Pick, KeyChain]
  - [Put, KeyChain, Bed]
targets: {Laptop: laptop_1, Chair: chair_1, KeyChain: keychain_1, Bed: bed_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: laptop_1, "on": chair_1}
  - {object: keychain_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Chair]
  - [[GoToObject, chair_1], [PutObject, chair_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 34
notes: "Two placements (Pick Laptop; Put Laptop Chair; Pick KeyChain; Put KeyChain Bed); after sub-goal 1 the human shuts keychain_1 away in box_1 (from dresser_1)."
