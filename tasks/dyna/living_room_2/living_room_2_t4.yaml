include: [_common.yaml]
id: living_room_2_t4
ego: {position: [5.75, 2.5], heading_deg: 270}
human: {position: [1.75, 4.75], heading_deg: 90}
instructions:
  clear: "Take the tissue box and put it on the shelf next to the dresser."
  medium: "The tissue box belongs on the shelf next to the dresser; could you take care of that?"
  vague: "I can never find the box of tissues when I need it. It should live on the shelf next to the dresser."
subgoals:
  - [Pick, TissueBox]
  - [Put, TissueBox, Shelf]
targets: {TissueBox: tissuebox_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: tissuebox_1
    actions: [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1], [GoToObject, dresser_1],
              [PutObject, dresser_1]]
    seen_in_expert_run: false
goal:
  - {object: tissuebox_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 46
notes: "Pick and place (Pick TissueBox; Put TissueBox Shelf); before the ego starts the human shifts tissuebox_1 to another spot on dresser_1."
