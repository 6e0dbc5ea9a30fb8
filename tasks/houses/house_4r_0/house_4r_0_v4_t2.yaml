include: [_common.yaml]
id: house_4r_0_v4_t2
ego: {position: [5.5, 4.0], heading_deg: 270}
human: {position: [2.0, 10.5], heading_deg: 180}
instructions:
  clear: "First pick up the butter knife and place it on the dining table. Next, pick up the basketball and place it on the dresser next to the sofa in the living room."
  medium: "Could you put the butter knife on the dining table and my basketball on the dresser next to the sofa in the living room?"
  vague: "Before I sit down, I'd like the little knife for butter on the dining table and the ball for shooting hoops on the dresser next to the couch in the living room."
subgoals:
  - [Pick, ButterKnife]
  - [Put, ButterKnife, DiningTable]
  - [Pick, BasketBall]
  - [Put, BasketBall, Dresser]
targets: {ButterKnife: butterknife_1, DiningTable: diningtable_1, BasketBall: basketball_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: basketball_1
    actions: [[GoToObject, basketball_1], [PickupObject, basketball_1], [GoToObject, desk_1], [PutObject, desk_1]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, "on": diningtable_1}
  - {object: basketball_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
  # [Pick, BasketBall]
  - [[GoToObject, basketball_1], [PickupObject, basketball_1]]
  # [Put, BasketBall, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 151
notes: "Two placements (Pick ButterKnife; Put ButterKnife DiningTable; Pick BasketBall; Put BasketBall Dresser); after sub-goal 1 the human shifts basketball_1 a short way, from dresser_2 to desk_1."
