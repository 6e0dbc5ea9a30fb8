include: [_common.yaml]
id: house_3r_0_v5_t2
ego: {position: [1.75, 1.5], heading_deg: 270}
human: {position: [2.75, 10.25], heading_deg: 90}
instructions:
  clear: "Pick up the butter knife and place it in the bowl. Then pick up the bowl and set it on the dresser next to the ottoman in the living room."
  medium: "Could you drop the butter knife in the bowl and carry the bowl over to the dresser next to the ottoman in the living room?"
  vague: "The little knife for butter should be kept in the bowl, and the bowl itself belongs on the dresser next to the ottoman in the living room."
subgoals:
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Bowl]
  - [Pick, Bowl]
  - [Put, Bowl, Dresser]
targets: {Bowl: bowl_1, ButterKnife: butterknife_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: bowl_1
    actions: [[GoToObject, bowl_1], [PickupObject, bowl_1], [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: bowl_1}
  - {object: bowl_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, ButterKnife]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Bowl]
  - [[GoToObject, bowl_1], [PutObject, bowl_1]]
  # [Pick, Bowl]
  - [[GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 127
notes: "Nest into a movable receptacle and carry it (Pick ButterKnife; Put ButterKnife Bowl; Pick Bowl; Put Bowl Dresser); after sub-goal 2 the human carries bowl_1 (with butterknife_1 in it) from countertop_3 to shelf_3."
