include: [_common.yaml]
id: gen_living_room_1_t2
ego: {position: [2.0, 3.75], heading_deg: 270}
human: {position: [3.75, 1.25], heading_deg: 180}
instructions:
  clear: "Pick up the credit card and place it in the box. Then pick up the box and set it on the shelf."
  medium: "Could you drop the credit card in the box and carry the box over to the shelf?"
  vague: "My card for paying should be kept in the box, and the box itself belongs on the shelf."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, Box]
  - [Pick, Box]
  - [Put, Box, Shelf]
targets: {Box: box_1, CreditCard: creditcard_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: true
goal:
  - {object: creditcard_1, in: box_1}
  - {object: box_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 32
notes: "Nest into a movable receptacle and carry it (Pick CreditCard; Put CreditCard Box; Pick Box; Put Box Shelf); after sub-goal 1 the human moves box_1 from dresser_1 to sofa_1."
