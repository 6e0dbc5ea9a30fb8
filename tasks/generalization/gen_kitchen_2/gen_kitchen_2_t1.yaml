include: [_common.yaml]
id: gen_kitchen_2_t1
ego: {position: [3.75, 2.0], heading_deg: 270}
human: {position: [1.0, 1.25], heading_deg: 90}
instructions:
  clear: "Open the microwave, pick up the bowl, put it in the cabinet, and then close the microwave."
  medium: "Could you get the bowl out of the microwave, put it in the cabinet, and shut the microwave again?"
  vague: "I don't want the cereal bowl in the microwave any more; it should be in the cabinet. And don't leave the microwave open."
subgoals:
  - [Open, Microwave]
  - [Pick, Bowl]
  - [Put, Bowl, Cabinet]
  - [Close, Microwave]
targets: {Bowl: bowl_1, Microwave: microwave_1, Cabinet: cabinet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: bowl_1
    actions: [[GoToObject, bowl_1], [PickupObject, bowl_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: true
goal:
  - {object: bowl_1, in: cabinet_1}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Bowl]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 26
notes: "Take out of a closed receptacle, close it (Open Microwave; Pick Bowl; Put Bowl Cabinet; Close Microwave); after sub-goal 1 the human shuts bowl_1 away in fridge_1 (from microwave_1)."
