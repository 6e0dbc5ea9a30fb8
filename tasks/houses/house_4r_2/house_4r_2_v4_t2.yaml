include: [_common.yaml]
id: house_4r_2_v4_t2
ego: {position: [4.75, 2.75], heading_deg: 0}
human: {position: [3.25, 5.75], heading_deg: 180}
instructions:
  clear: "Pick up the soap bottle and put it in the drawer next to the towel holder in the bathroom, then pick up the pepper shaker and keep holding it."
  medium: "Could you put the soap bottle in the drawer next to the towel rail in the bathroom and then grab the pepper shaker for me?"
  vague: "Once the liquid soap is in the drawer next to the towel rail in the bathroom, could you hold on to something to pepper the food with for me?"
subgoals:
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
  - [Pick, PepperShaker]
targets: {SoapBottle: soapbottle_1, Drawer: drawer_2, PepperShaker: peppershaker_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: peppershaker_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, peppershaker_1],
              [PickupObject, peppershaker_1], [GoToObject, cabinet_2], [CloseObject, cabinet_2],
              [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbottle_1, in: Drawer}
  - {object: peppershaker_1, held: true}
expert:  # one block per sub-goal
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Drawer]
  - [[GoToObject, drawer_2], [OpenObject, drawer_2], [PutObject, drawer_2]]
  # [Pick, PepperShaker]
  - [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1]]
expert_steps: 102
notes: "Place, then hold another (Pick SoapBottle; Put SoapBottle Drawer; Pick PepperShaker); after sub-goal 1 the human shifts peppershaker_1 a short way, from cabinet_2 to countertop_1."
