include: [_common.yaml]
id: bathroom_4_v3_t2
ego: {position: [3.75, 1.0], heading_deg: 270}
human: {position: [2.0, 2.75], heading_deg: 270}
instructions:
  clear: "First pick up the spray bottle from the bathtub and place it on the shelf. Next, pick up the toilet paper from the drawer and place it on the toilet."
  medium: "Please move the spray bottle from the bathtub to the shelf, and after that the toilet paper from the drawer to the toilet."
  vague: "Let's tidy up: the cleaning spray from the bathtub goes on the shelf, and the spare roll from the drawer belongs on the toilet."
subgoals:
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Shelf]
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Toilet]
targets: {SprayBottle: spraybottle_1, Shelf: shelf_1, ToiletPaper: toiletpaper_2, Toilet: toilet_1}
external_agent:
  - trigger: {at_step: 16}
    kind: near_original
    object: toiletpaper_2
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, toiletpaper_2],
              [PickupObject, toiletpaper_2], [GoToObject, drawer_1], [CloseObject, drawer_1],
              [GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: spraybottle_1, "on": shelf_1}
  - {object: toiletpaper_2, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, ToiletPaper]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, toiletpaper_2], [PickupObject, toiletpaper_2]]
  # [Put, ToiletPaper, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 43
notes: "Two placements (Pick SprayBottle; Put SprayBottle Shelf; Pick ToiletPaper; Put ToiletPaper Toilet); at ego step 16 the human shifts toiletpaper_2 a short way, from drawer_1 to cabinet_1."
