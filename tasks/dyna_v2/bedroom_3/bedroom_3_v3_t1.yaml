include: [_common.yaml]
id: bedroom_3_v3_t1
ego: {position: [3.25, 1.75], heading_deg: 90}
human: {position: [5.0, 3.75], heading_deg: 90}
instructions:
  clear: "Pick up the credit card and put it in the box, then pick up the box and put it on the bed."
  medium: "Could you drop the credit card in the box and carry the box over to the bed?"
  vague: "My card for paying should be kept in the box, and the box itself belongs on the bed."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, Box]
  - [Pick, Box]
  - [Put, Box, Bed]
targets: {Box: box_1, CreditCard: creditcard_1, Bed: bed_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: creditcard_1, in: box_1}
  - {object: box_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 52
notes: "Nest into a movable receptacle and carry it (Pick CreditCard; Put CreditCard Box; Pick Box; Put Box Bed); before the ego starts the human moves box_1 from dresser_1 to sidetable_2."
