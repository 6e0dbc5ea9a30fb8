include: [_common.yaml]
id: gen_kitchen_1_t5
ego: {position: [4.25, 1.75], heading_deg: 270}
human: {position: [0.75, 3.0], heading_deg: 0}
instructions:
  clear: "Open the drawer, pick up the butter knife, put it in the sink, and then close the drawer."
  medium: "Please take the butter knife from the drawer to the sink, and close the drawer behind you."
  vague: "I don't want the little knife for butter in the drawer any more; it should be in the sink. And don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Sink]
  - [Close, Drawer]
targets: {ButterKnife: butterknife_1, Drawer: drawer_1, Sink: sink_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: butterknife_1
    actions: [[GoToObject, butterknife_1], [PickupObject, butterknife_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: sink_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 36
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick ButterKnife; Put ButterKnife Sink; Close Drawer); after sub-goal 1 the human shuts butterknife_1 away in cabinet_1 (from drawer_1)."
