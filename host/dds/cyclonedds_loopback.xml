<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on loopback only (tests and CI): no multicast, unicast discovery on
     127.0.0.1, a short lease so that a killed node is noticed within a second.
     Use: CYCLONEDDS_URI=file://$PWD/host/dds/cyclonedds_loopback.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers><Peer Address="127.0.0.1"/></Peers>
      <LeaseDuration>1s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
