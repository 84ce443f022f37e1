# The simulation's side of the planner's transport: the in-process message exchange
# (WireExchange), the DDS client (DdsExchange) and the stand-in primary planner of the
# supervisor's tests (PrimaryStandIn). It uses the DDS adapter and the simulation; the node
# and the supervisor (host/dds) do not use it.
add_library(rtplan_sim_transport STATIC wire_exchange.cpp dds_exchange.cpp primary_stand_in.cpp)
target_link_libraries(rtplan_sim_transport PUBLIC rtplan::dds rtplan::host PRIVATE rtplan::scene rtplan::warnings)
add_library(rtplan::sim_transport ALIAS rtplan_sim_transport)
