include: [_common.yaml]
id: living_room_2_v3_t3
ego: {position: [6.0, 3.5], heading_deg: 180}
human: {position: [1.5, 4.5], heading_deg: 0}
instructions:
  clear: "First pick up the cell phone and place it on the dresser. Next, pick up the tissue box and place it on the coffee table."
  medium: "Could you put my cell phone on the dresser and the tissue box on the coffee table?"
  vague: "Things are all over the place in the living room. My phone should be on the dresser, and I'd like the box of tissues on the coffee table too."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Dresser]
  - [Pick, TissueBox]
  - [Put, TissueBox, CoffeeTable]
targets: {CellPhone: cellphone_1, Dresser: dresser_1, TissueBox: tissuebox_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, "on": dresser_1}
  - {object: tissuebox_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 70
notes: "Two placements (Pick CellPhone; Put CellPhone Dresser; Pick TissueBox; Put TissueBox CoffeeTable); before the ego starts the human shuts cellphone_1 away in box_1 (from tvstand_1)."
