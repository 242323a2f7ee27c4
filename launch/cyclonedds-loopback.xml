<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on a loopback interface without multicast (this machine's lo):
     unicast discovery to localhost, enough participant indices for 52+
     processes (the default of 9 fails past 9). The same as the built-in default
     of dds/dds_config.cc, as a file to copy and edit. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <FragmentSize>4000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <!-- Cyclone's 10 s lease has every participant renew its liveliness
           with every peer (a sample, acknowledged) every 8 s; see
           docs/distributed.md, "Network configuration". -->
      <LeaseDuration>60 s</LeaseDuration>
      <!-- Announcements stay at every 8 s (60 s would make them 30 s): a round
           repairs discovery after a start-up burst lost one. -->
      <SPDPInterval>8 s</SPDPInterval>
      <Peers><Peer address="localhost"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
