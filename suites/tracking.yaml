# Paper Table 4: robustness to imperfect tracking of the external agent.
name: tracking
title: "External-agent tracking (paper Table 4)"
method: hitmem
tasks: dyna
variants:
  - {name: full}
  - {name: trajectory only, set: {affinity: false}}
  - {name: affinity only, set: {agent_dropout: 1.0}}   # the agent is never seen: affinity over all carriers
  - {name: 30% dropout, set: {agent_dropout: 0.3}}
  - {name: "noisy (sigma 0.02)", set: {agent_pos_sigma: 0.02}}
