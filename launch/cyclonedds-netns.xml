<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS inside a network namespace whose lo has multicast switched on
     (docs/distributed.md: ip netns add NS; ip -n NS link set lo up multicast on;
     ip -n NS route add 224.0.0.0/4 dev lo). The world's Frame then leaves as one
     multicast send instead of one unicast per robot, and discovery is multicast. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo" multicast="true"/></Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <FragmentSize>4000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
