include: [_common.yaml]
id: living_room_3_v3_t1
ego: {position: [1.5, 3.0], heading_deg: 270}
human: {position: [3.75, 1.25], heading_deg: 180}
instructions:
  clear: "First pick up the credit card and place it on the ottoman. Next, pick up the watch and place it on the side table next to the house plant."
  medium: "Please move the credit card to the ottoman, and after that the watch to the side table next to the house plant."
  vague: "Things are all over the place in the living room. My card for paying should be on the ottoman, and I'd like the thing I wear on my wrist on the side table next to the house plant too."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, Ottoman]
  - [Pick, Watch]
  - [Put, Watch, SideTable]
targets: {CreditCard: creditcard_1, Ottoman: ottoman_1, Watch: watch_1, SideTable: sidetable_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, "on": ottoman_1}
  - {object: watch_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Ottoman]
  - [[GoToObject, ottoman_1], [PutObject, ottoman_1]]
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
expert_steps: 49
notes: "Two placements (Pick CreditCard; Put CreditCard Ottoman; Pick Watch; Put Watch SideTable); before the ego starts the human moves watch_1 from dresser_1 to tvstand_1."
