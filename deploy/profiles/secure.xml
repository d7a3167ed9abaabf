<?xml version="1.0" encoding="UTF-8" ?>
<!-- Participant profile "secure": the loopback transport and discovery set-up
     (UDPv4 on 127.0.0.1, no multicast, no shared memory, 2 s lease) plus DDS
     Security: authentication with PKI-DH (certificates of the identity CA,
     minus those in its revocation list),
     access control with the signed governance and this identity's signed
     permissions (permissions CA), and AES-GCM-GMAC encryption of everything on
     the wire (as the governance asks). The material comes from
     deploy/security/make_security.sh into $PASILLO_SECURITY_DIR; the identity
     is ${PASILLO_IDENTITY}: the component's name (laser, filter, navigator,
     gateway, viewer, sim; "operator" for the pasillo CLI) or its identity option.
     $PASILLO_DDS_INTERFACE and $PASILLO_DDS_PEERS replace the loopback
     addresses on a LAN. See docs/SECURITY.md. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>pasillo_udp_secure</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- initial peers are tried on the ports of participant ids 0..15 -->
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="secure">
      <rtps>
        <name>pasillo</name>
        <propertiesPolicy>
          <properties>
            <property>
              <name>pasillo.requires</name>
              <value>PASILLO_SECURITY_DIR</value>
            </property>
            <!-- Authentication: who you are -->
            <property>
              <name>dds.sec.auth.plugin</name>
              <value>builtin.PKI-DH</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.identity_ca</name>
              <value>file://${PASILLO_SECURITY_DIR}/ca/identity_ca.cert.pem</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name>
              <value>file://${PASILLO_SECURITY_DIR}/identities/${PASILLO_IDENTITY}/cert.pem</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.identity_crl</name>
              <value>file://${PASILLO_SECURITY_DIR}/ca/identity_ca.crl.pem</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.private_key</name>
              <value>file://${PASILLO_SECURITY_DIR}/identities/${PASILLO_IDENTITY}/key.pem</value>
            </property>
            <!-- Access control: what you may do -->
            <property>
              <name>dds.sec.access.plugin</name>
              <value>builtin.Access-Permissions</value>
            </property>
            <property>
              <name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name>
              <value>file://${PASILLO_SECURITY_DIR}/ca/permissions_ca.cert.pem</value>
            </property>
            <property>
              <name>dds.sec.access.builtin.Access-Permissions.governance</name>
              <value>file://${PASILLO_SECURITY_DIR}/governance.p7s</value>
            </property>
            <property>
              <name>dds.sec.access.builtin.Access-Permissions.permissions</name>
              <value>file://${PASILLO_SECURITY_DIR}/identities/${PASILLO_IDENTITY}/permissions.p7s</value>
            </property>
            <!-- Cryptography: what the governance protects is encrypted and authenticated -->
            <property>
              <name>dds.sec.crypto.plugin</name>
              <value>builtin.AES-GCM-GMAC</value>
            </property>
          </properties>
        </propertiesPolicy>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>pasillo_udp_secure</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>2</sec>
              <nanosec>0</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
