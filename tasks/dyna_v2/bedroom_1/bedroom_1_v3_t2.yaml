include: [_common.yaml]
id: bedroom_1_v3_t2
ego: {position: [1.75, 1.0], heading_deg: 90}
human: {position: [3.75, 3.25], heading_deg: 180}
instructions:
  clear: "First pick up the cell phone and place it on the bed. Next, pick up the laptop and place it on the shelf."
  medium: "Please move my cell phone to the bed, and after that my laptop to the shelf."
  vague: "Before I sit down, I'd like my phone on the bed and my computer on the shelf."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Bed]
  - [Pick, Laptop]
  - [Put, Laptop, Shelf]
targets: {CellPhone: cellphone_1, Bed: bed_1, Laptop: laptop_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, sidetable_1],
              [PutObject, sidetable_1]]
    seen_in_expert_run: true
  - trigger: {at_step: 23}
    kind: near_original
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, chair_1], [PutObject, chair_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, "on": bed_1}
  - {object: laptop_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 45
notes: "Two placements (Pick CellPhone; Put CellPhone Bed; Pick Laptop; Put Laptop Shelf); before the ego starts the human moves cellphone_1 from sidetable_2 to sidetable_1; at ego step 23 the human shifts laptop_1 a short way, from desk_1 to chair_1."
