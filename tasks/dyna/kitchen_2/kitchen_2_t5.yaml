include: [_common.yaml]
id: kitchen_2_t5
ego: {position: [1.5, 1.25], heading_deg: 0}
human: {position: [4.5, 2.5], heading_deg: 270}
instructions:
  clear: "First pick up the bread and place it in the pan. Next, pick up the spatula and place it in the sink."
  medium: "Please move the bread to the pan, and after that the spatula to the sink."
  vague: "Let's tidy up: the loaf goes in the pan, and the pancake flipper belongs in the sink."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Pan]
  - [Pick, Spatula]
  - [Put, Spatula, Sink]
targets: {Bread: bread_1, Pan: pan_1, Spatula: spatula_1, Sink: sink_1}
external_agent:
  - trigger: {at_step: 10}
    kind: closed_receptacle
    object: spatula_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spatula_1], [PickupObject, spatula_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
              [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: true
goal:
  - {object: bread_1, in: pan_1}
  - {object: spatula_1, in: sink_1}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, Spatula]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
     [GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
expert_steps: 23
notes: "Two placements (Pick Bread; Put Bread Pan; Pick Spatula; Put Spatula Sink); at ego step 10 the human shuts spatula_1 away in cabinet_2 (from drawer_1)."
