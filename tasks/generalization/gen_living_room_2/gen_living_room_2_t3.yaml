include: [_common.yaml]
id: gen_living_room_2_t3
ego: {position: [5.0, 1.75], heading_deg: 180}
human: {position: [4.25, 3.25], heading_deg: 0}
instructions:
  clear: "Open the box, pick up the key chain, put it in the box, and close the box."
  medium: "Can you put the key chain away in the box and close it afterwards?"
  vague: "My key ring should be kept in the box, and please don't leave the box open."
subgoals:
  - [Open, Box]
  - [Pick, KeyChain]
  - [Put, KeyChain, Box]
  - [Close, Box]
targets: {Box: box_1, KeyChain: keychain_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: false
goal:
  - {object: keychain_1, in: box_1}
  - {object: box_1, open: false}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
  # [Close, Box]
  - [[GoToObject, box_1], [CloseObject, box_1]]
expert_steps: 46
notes: "Open, put in, close (Open Box; Pick KeyChain; Put KeyChain Box; Close Box); after sub-goal 1 the human moves keychain_1 from coffeetable_1 to dresser_1."
