include: [_common.yaml]
id: house_2r_2_v5_t4
ego: {position: [5.75, 2.0], heading_deg: 90}
human: {position: [7.5, 0.5], heading_deg: 270}
instructions:
  clear: "First pick up the credit card and place it on the sofa. Next, pick up the bowl and place it in the cabinet next to the drawer in the kitchen."
  medium: "Please move the credit card to the couch, and after that the bowl to the cabinet next to the drawer in the kitchen."
  vague: "Things are all over the place in the living room. My card for paying should be on the couch, and I'd like the cereal bowl in the cabinet next to the drawer in the kitchen too."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, Sofa]
  - [Pick, Bowl]
  - [Put, Bowl, Cabinet]
targets: {CreditCard: creditcard_1, Sofa: sofa_1, Bowl: bowl_1, Cabinet: cabinet_2}
external_agent:
  - trigger: {at_step: 22}
    kind: other_carrier
    object: bowl_1
    actions: [[GoToObject, bowl_1], [PickupObject, bowl_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, "on": sofa_1}
  - {object: bowl_1, in: Cabinet}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
  # [Pick, Bowl]
  - [[GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [PutObject, cabinet_2]]
expert_steps: 63
notes: "Two placements (Pick CreditCard; Put CreditCard Sofa; Pick Bowl; Put Bowl Cabinet); at ego step 22 the human moves bowl_1 from countertop_1 to countertop_2."
