<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only Cyclone DDS configuration for tests and single-machine runs: nothing leaves on
     another interface, no multicast, unicast discovery to 127.0.0.1 only. Use with
     CYCLONEDDS_URI=file:///<abs path>/assets/cyclonedds-loopback.xml. The domain id comes from each
     program's --domain (give every test its own). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
    <SharedMemory><Enable>false</Enable></SharedMemory>
  </Domain>
</CycloneDDS>
