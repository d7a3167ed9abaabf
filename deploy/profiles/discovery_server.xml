<?xml version="1.0" encoding="UTF-8" ?>
<!-- The Discovery Server that "discovery" clients use, run on the ground PC as
       fastdds discovery -i 0 -l <ground address> -p 11811 -x discovery_server@<this file>
     (deploy/systemd/pasillo-discovery.service). UDPv4 only, no shared memory,
     no multicast; the address and port come from -l and -p. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>pasillo_udp_discovery_server</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="discovery_server">
      <rtps>
        <name>pasillo-discovery-server</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>pasillo_udp_discovery_server</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration>
              <sec>1</sec>
              <nanosec>0</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>200000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
