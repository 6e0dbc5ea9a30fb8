include: [_common.yaml]
id: house_2r_1_v5_t2
ego: {position: [4.0, 2.25], heading_deg: 270}
human: {position: [9.25, 4.0], heading_deg: 90}
instructions:
  clear: "Pick up the box and put it on the side table next to the dresser in the living room, then pick up the egg and put it on the dresser."
  medium: "Please move the box to the side table next to the dresser in the living room, and after that the egg to the dresser."
  vague: "Let's tidy up: the little storage box goes on the side table next to the dresser in the living room, and the egg for breakfast belongs on the dresser."
subgoals:
  - [Pick, Box]
  - [Put, Box, SideTable]
  - [Pick, Egg]
  - [Put, Egg, Dresser]
targets: {Box: box_1, SideTable: sidetable_2, Egg: egg_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: egg_1
    actions: [[GoToObject, egg_1], [PickupObject, egg_1], [GoToObject, microwave_1], [OpenObject, microwave_1],
              [PutObject, microwave_1], [CloseObject, microwave_1]]
    seen_in_expert_run: false
goal:
  - {object: box_1, "on": SideTable}
  - {object: egg_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, Egg]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 99
notes: "Two placements (Pick Box; Put Box SideTable; Pick Egg; Put Egg Dresser); after sub-goal 1 the human shifts egg_1 a short way, from countertop_2 to microwave_1."
