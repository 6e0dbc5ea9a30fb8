include: [_common.yaml]
id: living_room_1_v3_t2
ego: {position: [0.75, 1.0], heading_deg: 90}
human: {position: [4.75, 3.0], heading_deg: 0}
instructions:
  clear: "Pick up the statue and put it on the side table next to the sofa, then pick up the credit card and put it on the ottoman."
  medium: "I need the statue on the side table next to the couch and my credit card on the ottoman, please."
  vague: "Let's tidy up: the little sculpture goes on the side table next to the sofa, and my card for paying belongs on the ottoman."
subgoals:
  - [Pick, Statue]
  - [Put, Statue, SideTable]
  - [Pick, CreditCard]
  - [Put, CreditCard, Ottoman]
targets: {Statue: statue_1, SideTable: sidetable_1, CreditCard: creditcard_1, Ottoman: ottoman_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: creditcard_1
    actions: [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1],
              [GoToObject, box_1], [CloseObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: false
goal:
  - {object: statue_1, "on": SideTable}
  - {object: creditcard_1, "on": ottoman_1}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Ottoman]
  - [[GoToObject, ottoman_1], [PutObject, ottoman_1]]
expert_steps: 38
notes: "Two placements (Pick Statue; Put Statue SideTable; Pick CreditCard; Put CreditCard Ottoman); after sub-goal 1 the human shifts creditcard_1 a short way, from box_1 to sofa_1."
