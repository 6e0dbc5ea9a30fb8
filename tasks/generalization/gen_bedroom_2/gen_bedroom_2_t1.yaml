include: [_common.yaml]
id: gen_bedroom_2_t1
ego: {position: [4.25, 1.25], heading_deg: 0}
human: {position: [2.75, 2.5], heading_deg: 0}
instructions:
  clear: "Open the box, pick up the credit card, and put it in the box; leave the box open."
  medium: "Could you open the box and put the credit card inside? You can leave it open."
  vague: "I'd like my card for paying in the box, and leave it open so I can check on it."
subgoals:
  - [Open, Box]
  - [Pick, CreditCard]
  - [Put, CreditCard, Box]
targets: {Box: box_1, CreditCard: creditcard_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: creditcard_1
    actions: [[GoToObject, creditcard_1], [PickupObject, creditcard_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, in: box_1}
  - {object: box_1, open: true}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
expert_steps: 19
notes: "Open and put in (Open Box; Pick CreditCard; Put CreditCard Box); after sub-goal 1 the human moves creditcard_1 from sidetable_1 to sidetable_2."
