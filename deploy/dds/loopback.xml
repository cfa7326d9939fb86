<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Loopback-only participant profile (Fast DDS 2.9) used by every test, demo and
  benchmark: UDPv4 restricted to 127.0.0.1 plus shared memory, no builtin
  transports, discovery by unicast to 127.0.0.1 only (no multicast).
  The UDP sockets ask for a 4 MiB receive buffer: Fast DDS 2.9 sends the IMU
  batches between processes over UDP here, and the kernel's default buffer
  (212992 bytes) overflowed at the recorder under 15,000 messages/s. Linux
  caps the buffer at net.core.rmem_max without an error; the package raises
  it (deploy/sysctl/60-wns-gps.conf).
  Load with FASTRTPS_DEFAULT_PROFILES_FILE=deploy/dds/loopback.xml and call
  DomainParticipantFactory::load_profiles() before get_default_participant_qos().
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>udp_loopback</transport_id>
          <transport_id>shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
