include: [_common.yaml]
id: kitchen_2_t1
ego: {position: [1.75, 2.5], heading_deg: 180}
human: {position: [4.5, 2.75], heading_deg: 90}
instructions:
  clear: "Open the refrigerator, pick up the egg, put it in the sink, and then close the refrigerator."
  medium: "Please take the egg from the fridge to the sink, and close the fridge behind you."
  vague: "I don't want the egg for breakfast in the refrigerator any more; it should be in the sink. And don't leave the fridge open."
subgoals:
  - [Open, Fridge]
  - [Pick, Egg]
  - [Put, Egg, Sink]
  - [Close, Fridge]
targets: {Egg: egg_1, Fridge: fridge_1, Sink: sink_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, bowl_1], [PickupObject, bowl_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: egg_1, in: sink_1}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 27
notes: "Take out of a closed receptacle, close it (Open Fridge; Pick Egg; Put Egg Sink; Close Fridge); before the ego starts the human carries bowl_1 (with egg_1) from fridge_1 to shelf_1."
