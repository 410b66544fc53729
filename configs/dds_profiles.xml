<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS participant profiles of subtask (a run config's dds.profile picks one).
  Built-in transports are always off: Fast DDS's defaults would send discovery multicast out of
  every network interface. Spreading a run over a network is an explicit opt-in.
  Leases are 3 s (Fast DDS's default is 20 s), so a participant that died is dropped quickly.
-->
<dds>
  <profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
        <!-- Messages a participant's port holds before it drops (Fast DDS: 512). A launcher
             that fell that far behind lost samples there, and their reliable repair cost it
             four times the CPU: recorded runs of simulation 1 ran at 1400-2000 steps/s in 4
             of 8 runs, 3190-3830 in 8 of 8 with 4096. -->
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>udp_any</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: one host, UDP on 127.0.0.1 for discovery, shared memory (and UDP) for data. -->
    <participant profile_name="loopback">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <!-- Discovery over UDP only: over shared memory, 5 of 60 runs started five at a
               time on a loaded 2-core machine never discovered the plant (0 of 120 so). -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <metatrafficMulticastLocatorList>
            <locator><udpv4><address>239.255.0.1</address></udpv4></locator>
          </metatrafficMulticastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!-- One host, UDP on 127.0.0.1 only (no shared memory). -->
    <participant profile_name="udp_loopback">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>udp_loopback</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- One host, shared memory only (discovery too: less robust when many participants start
         at once on a loaded machine, see the loopback profile). -->
    <participant profile_name="shm">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>shm</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Several hosts on a private subnet, found by unicast initial peers. The addresses are
         those of the project's two-namespace test (tests/dds_test.sh two_hosts); edit them for your
         network. Use it only where every interface of the host is on that network. -->
    <participant profile_name="subnet">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>udp_any</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>10.77.0.1</address></udpv4></locator>
            <locator><udpv4><address>10.77.0.2</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- A Fast DDS discovery server on this host (start it with
         `fastdds discovery -i 0 -l 127.0.0.1 -p 11811`); data over UDP on 127.0.0.1. -->
    <participant profile_name="discovery_server">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>udp_loopback</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
