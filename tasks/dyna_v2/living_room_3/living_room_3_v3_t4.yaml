include: [_common.yaml]
id: living_room_3_v3_t4
ego: {position: [1.75, 3.25], heading_deg: 180}
human: {position: [3.75, 1.5], heading_deg: 270}
instructions:
  clear: "First pick up the tissue box and place it on the side table next to the painting. Next, pick up the CD and place it on the ottoman."
  medium: "Please move the tissue box to the side table next to the painting, and after that the CD to the ottoman."
  vague: "Let's tidy up: the box of tissues goes on the side table next to the painting, and my music disc belongs on the ottoman."
subgoals:
  - [Pick, TissueBox]
  - [Put, TissueBox, SideTable]
  - [Pick, CD]
  - [Put, CD, Ottoman]
targets: {TissueBox: tissuebox_1, SideTable: sidetable_2, CD: cd_1, Ottoman: ottoman_1}
external_agent:
  - trigger: {at_step: 12}
    kind: moved_receptacle
    object: cd_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: tissuebox_1, "on": SideTable}
  - {object: cd_1, "on": ottoman_1}
expert:  # one block per sub-goal
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, CD]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Ottoman]
  - [[GoToObject, ottoman_1], [PutObject, ottoman_1]]
expert_steps: 48
notes: "Two placements (Pick TissueBox; Put TissueBox SideTable; Pick CD; Put CD Ottoman); at ego step 12 the human carries box_1 (with cd_1) from coffeetable_1 to tvstand_1."
