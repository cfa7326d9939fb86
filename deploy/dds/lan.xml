<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Participant profile for a deployment on a wearer gateway's LAN (Fast DDS 2.9):
  UDPv4 on the interface given below plus shared memory, discovery by unicast
  to the listed peers (no multicast). Edit the addresses for the site; never
  use it in tests (they use loopback.xml).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_lan</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>192.168.10.2</address></interfaceWhiteList>
        <!-- 4 MiB, as in loopback.xml; net.core.rmem_max must allow it (deploy/sysctl). -->
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="lan">
      <rtps>
        <userTransports>
          <transport_id>udp_lan</transport_id>
          <transport_id>shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>192.168.10.2</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>192.168.10.2</address></udpv4></locator>
            <locator><udpv4><address>192.168.10.3</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
