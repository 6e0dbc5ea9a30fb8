include: [_common.yaml]
id: gen_kitchen_2_t2
ego: {position: [4.5, 2.75], heading_deg: 270}
human: {position: [1.5, 0.25], heading_deg: 270}
instructions:
  clear: "Open the cabinet, pick up the cup, and put it in the cabinet; leave the cabinet open."
  medium: "Could you open the cabinet and put my cup inside? You can leave it open."
  vague: "I'd like my drinking cup in the cabinet, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, Cup]
  - [Put, Cup, Cabinet]
targets: {Cabinet: cabinet_1, Cup: cup_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: cup_1
    actions: [[GoToObject, cup_1], [PickupObject, cup_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: true
goal:
  - {object: cup_1, in: cabinet_1}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Cup]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 21
notes: "Open and put in (Open Cabinet; Pick Cup; Put Cup Cabinet); after sub-goal 1 the human shuts cup_1 away in fridge_1 (from coffeemachine_1)."
