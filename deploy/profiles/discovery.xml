<?xml version="1.0" encoding="UTF-8" ?>
<!-- Participant profile "discovery": a Discovery Server client. Participants
     do not find each other by announcements to every peer: each client talks
     to the server(s) in $PASILLO_DISCOVERY_SERVER ("IPv4:port[;IPv4:port]",
     the position in the list is the server id, as `fastdds discovery -i ID`),
     which tells it who else publishes what. UDPv4 only, on this host's address
     ($PASILLO_DDS_INTERFACE), no multicast, no shared memory, 1 s lease.
     The server runs on the ground PC (deploy/systemd/pasillo-discovery.service,
     deploy/profiles/discovery_server.xml). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>pasillo_udp_discovery</transport_id>
        <type>UDPv4</type>
        <!-- replaced by $PASILLO_DDS_INTERFACE; loopback until then -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="discovery">
      <rtps>
        <name>pasillo</name>
        <propertiesPolicy>
          <properties>
            <property>
              <name>pasillo.requires</name>
              <value>PASILLO_DDS_INTERFACE,PASILLO_DISCOVERY_SERVER</value>
            </property>
          </properties>
        </propertiesPolicy>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>pasillo_udp_discovery</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <!-- the servers come from $PASILLO_DISCOVERY_SERVER -->
            <clientAnnouncementPeriod>
              <sec>0</sec>
              <nanosec>200000000</nanosec>
            </clientAnnouncementPeriod>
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
