<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for a swarm spread over several hosts (docker/compose.multihost.yaml):
     unicast discovery to a list of peer hosts, no multicast. Multicast across
     container networks, overlays and cloud networks is unreliable or absent,
     as users of DDS in Docker report, so discovery must not depend on it.

     Cyclone expands ${VAR:-default} in this file from each process's
     environment (compose passes them on):
       SWARM_DDS_INTERFACE  the interface the swarm's traffic uses on this host
                            (e.g. eth0; default lo, which keeps a one-machine
                            trial on loopback)
       SWARM_PEER_1..8      the hosts of the swarm, names or addresses; list
                            every host, this one included, in the same order
                            everywhere (default localhost)
     MaxAutoParticipantIndex: Cyclone's default of 9 fails past 9 processes on
     one host (each process takes an index, and unicast discovery sends to the
     ports of indices 0..max on every peer); 120 leaves room for 50 robots
     plus the world and the monitor on one host. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="${SWARM_DDS_INTERFACE:-lo}"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <FragmentSize>4000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <LeaseDuration>60 s</LeaseDuration>
      <SPDPInterval>8 s</SPDPInterval>
      <Peers>
        <Peer address="${SWARM_PEER_1:-localhost}"/>
        <Peer address="${SWARM_PEER_2:-localhost}"/>
        <Peer address="${SWARM_PEER_3:-localhost}"/>
        <Peer address="${SWARM_PEER_4:-localhost}"/>
        <Peer address="${SWARM_PEER_5:-localhost}"/>
        <Peer address="${SWARM_PEER_6:-localhost}"/>
        <Peer address="${SWARM_PEER_7:-localhost}"/>
        <Peer address="${SWARM_PEER_8:-localhost}"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
