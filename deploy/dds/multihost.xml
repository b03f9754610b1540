<?xml version="1.0" encoding="utf-8"?>
<!-- eyeplant over several hosts without multicast: list every host of the deployment as a peer
     (edit the addresses), one interface per host, unicast discovery. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="10.0.0.1"/>
        <Peer address="10.0.0.2"/>
        <Peer address="10.0.0.3"/>
      </Peers>
      <LeaseDuration>2 s</LeaseDuration>
      <!-- announce to the peers every second (default 30 s): a host whose link comes back is found again quickly -->
      <SPDPInterval>1 s</SPDPInterval>
    </Discovery>
  </Domain>
</CycloneDDS>
