include: [_common.yaml]
id: house_3_v3_t2
ego: {position: [3.5, 3.0], heading_deg: 180}
human: {position: [7.25, 0.75], heading_deg: 90}
instructions:
  clear: "Open the microwave and pick up the tomato. Put it on the side table next to the shelf in the bedroom, then close the microwave."
  medium: "Please take the tomato from the microwave to the side table next to the shelf in the bedroom, and close the microwave behind you."
  vague: "I don't want the tomato for the salad in the microwave any more; it should be on the side table next to the shelf in the bedroom. And don't leave the microwave open."
subgoals:
  - [Open, Microwave]
  - [Pick, Tomato]
  - [Put, Tomato, SideTable]
  - [Close, Microwave]
targets: {Tomato: tomato_1, Microwave: microwave_1, SideTable: sidetable_4}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: tomato_1
    actions: [[GoToObject, tomato_1], [PickupObject, tomato_1], [GoToObject, countertop_3],
              [PutObject, countertop_3]]
    seen_in_expert_run: true
goal:
  - {object: tomato_1, "on": SideTable}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Tomato]
  - [[GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, SideTable]
  - [[GoToObject, sidetable_4], [PutObject, sidetable_4]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 145
notes: "Take out of a closed receptacle, close it (Open Microwave; Pick Tomato; Put Tomato SideTable; Close Microwave); after sub-goal 1 the human shifts tomato_1 a short way, from microwave_1 to countertop_3."
