include: [_common.yaml]
id: gen_bedroom_1_t2
ego: {position: [1.5, 0.25], heading_deg: 90}
human: {position: [2.5, 1.75], heading_deg: 0}
instructions:
  clear: "Take the basketball and place it on the dresser. After that, pick up the baseball bat and hold on to it."
  medium: "Could you put my basketball on the dresser and then grab my baseball bat for me?"
  vague: "Once the ball for shooting hoops is on the dresser, could you hold on to something to play baseball with for me?"
subgoals:
  - [Pick, BasketBall]
  - [Put, BasketBall, Dresser]
  - [Pick, BaseballBat]
targets: {BasketBall: basketball_1, Dresser: dresser_1, BaseballBat: baseballbat_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: baseballbat_1
    actions: [[GoToObject, baseballbat_1], [PickupObject, baseballbat_1], [GoToObject, desk_1], [PutObject, desk_1]]
    seen_in_expert_run: false
goal:
  - {object: basketball_1, "on": dresser_1}
  - {object: baseballbat_1, held: true}
expert:  # one block per sub-goal
  # [Pick, BasketBall]
  - [[GoToObject, basketball_1], [PickupObject, basketball_1]]
  # [Put, BasketBall, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, BaseballBat]
  - [[GoToObject, baseballbat_1], [PickupObject, baseballbat_1]]
expert_steps: 29
notes: "Place, then hold another (Pick BasketBall; Put BasketBall Dresser; Pick BaseballBat); after sub-goal 1 the human moves baseballbat_1 from dresser_1 to desk_1."
