include: [_common.yaml]
id: house_2r_2_v5_t2
ego: {position: [5.0, 1.75], heading_deg: 270}
human: {position: [7.5, 0.25], heading_deg: 0}
instructions:
  clear: "Pick up the newspaper and put it in the cabinet next to the drawer in the kitchen, then pick up the cell phone and put it on the counter top next to the coffee machine in the kitchen."
  medium: "Could you put the newspaper in the cabinet next to the drawer in the kitchen and the cell phone on the counter next to the coffee machine in the kitchen?"
  vague: "Before I sit down, I'd like today's paper in the cabinet next to the drawer in the kitchen and my phone on the counter top next to the coffee machine in the kitchen."
subgoals:
  - [Pick, Newspaper]
  - [Put, Newspaper, Cabinet]
  - [Pick, CellPhone]
  - [Put, CellPhone, CounterTop]
targets: {Newspaper: newspaper_1, Cabinet: cabinet_2, CellPhone: cellphone_1, CounterTop: countertop_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: newspaper_1, in: Cabinet}
  - {object: cellphone_1, "on": CounterTop}
expert:  # one block per sub-goal
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [PutObject, cabinet_2]]
  # [Pick, CellPhone]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 113
notes: "Two placements (Pick Newspaper; Put Newspaper Cabinet; Pick CellPhone; Put CellPhone CounterTop); after sub-goal 2 the human shuts cellphone_1 away in cabinet_1 (from dresser_1)."
