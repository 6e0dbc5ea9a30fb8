include: [_common.yaml]
id: bedroom_1_v3_t5
ego: {position: [1.75, 0.75], heading_deg: 0}
human: {position: [3.0, 2.75], heading_deg: 0}
instructions:
  clear: "First pick up the laptop and place it on the shelf. Next, pick up the basketball and place it on the desk."
  medium: "Could you put the laptop on the shelf and the basketball on the desk?"
  vague: "Things are all over the place in the bedroom. My computer should be on the shelf, and I'd like the ball for shooting hoops on the desk too."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, Shelf]
  - [Pick, BasketBall]
  - [Put, BasketBall, Desk]
targets: {Laptop: laptop_1, Shelf: shelf_1, BasketBall: basketball_1, Desk: desk_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: basketball_1
    actions: [[GoToObject, basketball_1], [PickupObject, basketball_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: laptop_1, "on": shelf_1}
  - {object: basketball_1, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, BasketBall]
  - [[GoToObject, basketball_1], [PickupObject, basketball_1]]
  # [Put, BasketBall, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 56
notes: "Two placements (Pick Laptop; Put Laptop Shelf; Pick BasketBall; Put BasketBall Desk); after sub-goal 1 the human moves basketball_1 from dresser_1 to sidetable_2."
