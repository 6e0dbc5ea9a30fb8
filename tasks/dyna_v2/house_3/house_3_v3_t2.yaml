include: [_common.yaml]
id: house_3_v3_t2
ego: {position: [2.75, 3.5], heading_deg: 0}
human: {position: [7.5, 1.5], heading_deg: 90}
instructions:
  clear: "First pick up the basketball and place it on the sofa. Next, pick up the pen and place it on the side table next to the house plant in the living room."
  medium: "Please move the basketball to the couch, and after that the pen to the side table next to the house plant in the living room."
  vague: "Before I sit down, I'd like the ball for shooting hoops on the sofa and the thing I write with on the side table next to the house plant in the living room."
subgoals:
  - [Pick, BasketBall]
  - [Put, BasketBall, Sofa]
  - [Pick, Pen]
  - [Put, Pen, SideTable]
targets: {BasketBall: basketball_1, Sofa: sofa_1, Pen: pen_1, SideTable: sidetable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: pen_1
    actions: [[GoToObject, box_2], [OpenObject, box_2], [GoToObject, pen_1], [PickupObject, pen_1],
              [GoToObject, box_2], [CloseObject, box_2], [GoToObject, chair_3], [PutObject, chair_3]]
    seen_in_expert_run: false
goal:
  - {object: basketball_1, "on": sofa_1}
  - {object: pen_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, BasketBall]
  - [[GoToObject, basketball_1], [PickupObject, basketball_1]]
  # [Put, BasketBall, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
  # [Pick, Pen]
  - [[GoToObject, pen_1], [PickupObject, pen_1]]
  # [Put, Pen, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
expert_steps: 120
notes: "Two placements (Pick BasketBall; Put BasketBall Sofa; Pick Pen; Put Pen SideTable); after sub-goal 1 the human shifts pen_1 a short way, from box_2 to chair_3."
