# Paper Table 6: instruction wording x planner. The llm planner joins when HITMEM_LLM_BASE_URL and
# HITMEM_LLM_MODEL are set (hitmem ablate descriptions --planners rule,oracle,llm).
name: descriptions
title: "Instruction wording (paper Table 6)"
method: hitmem
tasks: dyna
variants:
  - {name: rule / clear, planner: rule, instructions: clear}
  - {name: rule / medium, planner: rule, instructions: medium}
  - {name: rule / vague, planner: rule, instructions: vague}
  - {name: oracle / clear, planner: oracle, instructions: clear}
  - {name: llm / clear, planner: llm, instructions: clear, needs: llm}
  - {name: llm / vague, planner: llm, instructions: vague, needs: llm}
