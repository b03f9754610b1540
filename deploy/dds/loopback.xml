<?xml version="1.0" encoding="utf-8"?>
<!-- eyeplant on one machine: loopback only, unicast discovery (Debian's lo has no MULTICAST flag),
     enough participant indices for many clients and servers per domain, and a 2 s participant lease
     so that a lost server is noticed quickly. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>2 s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
