<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only Cyclone DDS configuration for tests and single-machine runs: nothing leaves on
     another interface, no multicast, unicast discovery to 127.0.0.1 only. Use with
     CYCLONEDDS_URI=file:///<abs path>/assets/cyclonedds-loopback.xml. The domain id comes from each
     program's domain option (give every test its own). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- Loopback's MTU is 64 KiB: a whole ROI JPEG (20-40 kB) goes as one DATA in one datagram
           instead of Cyclone's default 1344-byte fragments (25 DATAFRAGs in 3 datagrams of the
           default 14720-byte messages), so the receive thread wakes once per frame, not up to three
           times. (The values Cyclone's own microbenchmark script uses.) Larger samples still
           fragment, in 65000-byte pieces. -->
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>65000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
    <SharedMemory><Enable>false</Enable></SharedMemory>
  </Domain>
</CycloneDDS>
