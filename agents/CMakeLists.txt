# avt_agents: the Agent interface and the agents. Depends on avt_engine only.
add_library(avt_agents
  agent.cpp
  registry.cpp
  idle/idle_agent.cpp
  random/random_agent.cpp
  manual/script_agent.cpp
)
target_include_directories(avt_agents PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(avt_agents PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt_agents PUBLIC avt_engine)
