include: [_common.yaml]
id: gen_bedroom_2_t3
ego: {position: [4.25, 2.25], heading_deg: 270}
human: {position: [3.0, 2.25], heading_deg: 270}
instructions:
  clear: "Pick up the laptop and put it on the dresser, then pick up the cell phone and put it on the desk."
  medium: "Could you put my laptop on the dresser and my phone on the desk?"
  vague: "Let's tidy up: my computer goes on the dresser, and my phone belongs on the desk."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, Dresser]
  - [Pick, CellPhone]
  - [Put, CellPhone, Desk]
targets: {Laptop: laptop_1, Dresser: dresser_1, CellPhone: cellphone_1, Desk: desk_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: laptop_1, "on": dresser_1}
  - {object: cellphone_1, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 23
notes: "Two placements (Pick Laptop; Put Laptop Dresser; Pick CellPhone; Put CellPhone Desk); after sub-goal 2 the human shuts cellphone_1 away in box_1 (from shelf_1)."
