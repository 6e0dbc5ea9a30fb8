include: [_common.yaml]
id: house_4r_0_v5_t2
ego: {position: [5.0, 4.0], heading_deg: 90}
human: {position: [2.5, 10.25], heading_deg: 270}
instructions:
  clear: "Pick up the soap bar and put it on the counter top next to the stove burner in the kitchen, then pick up the credit card and keep holding it."
  medium: "Please set the soap bar on the counter next to the stove burner in the kitchen; after that, I'd like you to hold my credit card."
  vague: "The soap I wash my hands with should be on the counter next to the stove in the kitchen. After that I'll need something to pay with, so please keep it in hand."
subgoals:
  - [Pick, SoapBar]
  - [Put, SoapBar, CounterTop]
  - [Pick, CreditCard]
targets: {SoapBar: soapbar_1, CounterTop: countertop_3, CreditCard: creditcard_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: creditcard_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, creditcard_1],
              [PickupObject, creditcard_1], [GoToObject, cabinet_1], [CloseObject, cabinet_1], [GoToObject, box_1],
              [OpenObject, box_1], [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbar_1, "on": CounterTop}
  - {object: creditcard_1, held: true}
expert:  # one block per sub-goal
  # [Pick, SoapBar]
  - [[GoToObject, soapbar_1], [PickupObject, soapbar_1]]
  # [Put, SoapBar, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
expert_steps: 163
notes: "Place, then hold another (Pick SoapBar; Put SoapBar CounterTop; Pick CreditCard); after sub-goal 1 the human shuts creditcard_1 away in box_1 (from cabinet_1)."
