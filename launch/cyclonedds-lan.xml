<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for a normal LAN: multicast discovery on the default interface.
     launch/swarm_launch.sh --lan uses it; the built-in default (dds/dds_config.cc)
     is for loopback without multicast. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <AllowMulticast>true</AllowMulticast>
      <FragmentSize>4000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <!-- Cyclone's 10 s lease has every participant renew its liveliness
           with every peer (a sample, acknowledged) every 8 s; see
           docs/distributed.md, "Network configuration". -->
      <LeaseDuration>60 s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
