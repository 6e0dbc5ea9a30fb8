include: [_common.yaml]
id: house_4r_2_v5_t4
ego: {position: [5.0, 3.0], heading_deg: 90}
human: {position: [2.5, 6.25], heading_deg: 270}
instructions:
  clear: "Pick up the basketball and put it on the shelf next to the desk in the bedroom, then pick up the bowl and keep holding it."
  medium: "Please set my basketball on the shelf next to the desk in the bedroom; after that, I'd like you to hold the bowl."
  vague: "Once the ball for shooting hoops is on the shelf next to the desk in the bedroom, could you hold on to something to eat cereal from for me?"
subgoals:
  - [Pick, BasketBall]
  - [Put, BasketBall, Shelf]
  - [Pick, Bowl]
targets: {BasketBall: basketball_1, Shelf: shelf_4, Bowl: bowl_1}
external_agent:
  - trigger: {at_step: 20}
    kind: closed_receptacle
    object: bowl_1
    actions: [[GoToObject, bowl_1], [PickupObject, bowl_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
              [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: false
goal:
  - {object: basketball_1, "on": Shelf}
  - {object: bowl_1, held: true}
expert:  # one block per sub-goal
  # [Pick, BasketBall]
  - [[GoToObject, basketball_1], [PickupObject, basketball_1]]
  # [Put, BasketBall, Shelf]
  - [[GoToObject, shelf_4], [PutObject, shelf_4]]
  # [Pick, Bowl]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, bowl_1], [PickupObject, bowl_1]]
expert_steps: 83
notes: "Place, then hold another (Pick BasketBall; Put BasketBall Shelf; Pick Bowl); at ego step 20 the human shuts bowl_1 away in cabinet_2 (from countertop_3)."
