<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS between two machines (two ECUs: the planner node on one, the simulation or the
     rest of the stack on the other), unicast only: networks of vehicles and labs often drop
     multicast, and a node on the default configuration then never discovers its peer.
     Each side names its own address and the other's:
       RTPLAN_DDS_ADDRESS=<this host's address> RTPLAN_DDS_PEER=<the other host's address> \
       CYCLONEDDS_URI=file:///path/to/cyclonedds_two_hosts.xml rtplan node
     More peers: add <Peer Address="..."/> lines. ctest dds.two_hosts runs node and simulation
     in two network namespaces joined by a veth pair. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="${RTPLAN_DDS_ADDRESS}"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers><Peer Address="${RTPLAN_DDS_PEER}"/></Peers>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
