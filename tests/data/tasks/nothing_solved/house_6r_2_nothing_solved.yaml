# house_6r_2_v5_t3 as first drafted (983c8b6), before the drafter refused what the nothing probe solves: the
# class goal 'the mug on a counter top' is met by the human carrying the mug to the bathroom's counter top
include: [_common.yaml]
id: house_6r_2_nothing_solved
ego: {position: [6.5, 0.75], heading_deg: 90}
human: {position: [4.5, 7.5], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the microwave in the kitchen and pick up the mug. Put it on the counter top next to the microwave in the kitchen, then close the cabinet."
  medium: "Could you get my mug out of the cabinet next to the microwave in the kitchen, put it on the counter next to the microwave in the kitchen, and shut the cabinet again?"
  vague: "I don't want my coffee mug in the cabinet next to the microwave in the kitchen any more; it should be on the counter next to the microwave in the kitchen. And don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Mug]
  - [Put, Mug, CounterTop]
  - [Close, Cabinet]
targets: {Mug: mug_1, Cabinet: cabinet_2, CounterTop: countertop_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: mug_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, mug_1], [PickupObject, mug_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, countertop_4],
              [PutObject, countertop_4]]
    seen_in_expert_run: false
goal:
  - {object: mug_1, "on": CounterTop}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 217
notes: "Take out of a closed receptacle, close it (Open Cabinet; Pick Mug; Put Mug CounterTop; Close Cabinet); before the ego starts the human carries mug_1 from cabinet_2 in the kitchen to countertop_4 in the bathroom."
