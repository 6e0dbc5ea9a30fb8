include: [_common.yaml]
id: house_4r_0_v5_t4
ego: {position: [5.75, 4.25], heading_deg: 0}
human: {position: [2.25, 10.5], heading_deg: 180}
instructions:
  clear: "First pick up the vase and place it on the dresser next to the sofa in the living room. Next, pick up the newspaper and place it on the shelf next to the coffee table in the living room."
  medium: "Please move the vase to the dresser next to the sofa in the living room, and after that my newspaper to the shelf next to the coffee table in the living room."
  vague: "Before I sit down, I'd like the flower vase on the dresser next to the couch in the living room and today's paper on the shelf next to the coffee table in the living room."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, Dresser]
  - [Pick, Newspaper]
  - [Put, Newspaper, Shelf]
targets: {Vase: vase_1, Dresser: dresser_1, Newspaper: newspaper_1, Shelf: shelf_2}
external_agent:
  - trigger: {at_step: 25}
    kind: other_carrier
    object: newspaper_1
    actions: [[GoToObject, newspaper_1], [PickupObject, newspaper_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: vase_1, "on": Dresser}
  - {object: newspaper_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
expert_steps: 69
notes: "Two placements (Pick Vase; Put Vase Dresser; Pick Newspaper; Put Newspaper Shelf); at ego step 25 the human moves newspaper_1 from sidetable_2 to shelf_1."
