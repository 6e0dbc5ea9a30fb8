include: [_common.yaml]
id: living_room_1_t3
ego: {position: [1.5, 1.5], heading_deg: 270}
human: {position: [4.75, 3.0], heading_deg: 270}
instructions:
  clear: "Pick up the watch and put it on the dresser."
  medium: "Would you mind bringing my watch to the dresser?"
  vague: "I left the thing I wear on my wrist somewhere in the living room; please help me find it and leave it on the dresser."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Dresser]
targets: {Watch: watch_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 23
notes: "Pick and place (Pick Watch; Put Watch Dresser); before the ego starts the human shuts watch_1 away in box_1 (from sidetable_2)."
