<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <!-- The Flink runner of aerkit chains: a module of its own so the core (../pom.xml) keeps no Flink
       dependency. The core's build installs its jar (under a version of its build directory's own)
       and then runs this module's build against it (see the "flink" profile there), so `mvn test`
       at the top tests both. -->
  <groupId>io.aerkit</groupId>
  <artifactId>aerkit-flink</artifactId>
  <version>0.1.0</version>
  <packaging>jar</packaging>
  <name>aerkit-flink</name>
  <description>aerkit filter chains as an Apache Flink DataStream job.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <aerkit.buildDir>${project.basedir}/target</aerkit.buildDir>
    <aerkit.headless>true</aerkit.headless>
    <!-- the core this module builds against: 0.1.0 as `mvn install` at the top installs it; the
         core's own `mvn test` passes the version it installed for its build directory (../pom.xml) -->
    <aerkit.core.version>0.1.0</aerkit.core.version>
    <flink.version>2.3.0</flink.version>
    <junit.version>5.14.2</junit.version>
  </properties>

  <dependencies>
    <dependency><groupId>io.aerkit</groupId><artifactId>aerkit</artifactId><version>${aerkit.core.version}</version></dependency>
    <!-- Flink is provided: a cluster has it, the job jar (aerkit-flink-job.jar) leaves it out, and
         `aerkit flink` (the launcher) runs with these on its class path for the local MiniCluster. -->
    <dependency><groupId>org.apache.flink</groupId><artifactId>flink-streaming-java</artifactId><version>${flink.version}</version><scope>provided</scope></dependency>
    <dependency><groupId>org.apache.flink</groupId><artifactId>flink-clients</artifactId><version>${flink.version}</version><scope>provided</scope></dependency>
    <!-- Flink brings slf4j-api 1.7, which ignores the core's slf4j-nop 2 (and warns on every run) -->
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId><version>2.0.18</version><scope>provided</scope></dependency>
    <dependency><groupId>org.apache.flink</groupId><artifactId>flink-connector-base</artifactId><version>${flink.version}</version><scope>provided</scope></dependency>

    <dependency><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter</artifactId><version>${junit.version}</version><scope>test</scope></dependency>
  </dependencies>

  <build>
    <directory>${aerkit.buildDir}</directory>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
          <compilerArgs><arg>-Xlint:all,-processing,-serial,-options</arg></compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <argLine>-Xmx2g -Djava.awt.headless=${aerkit.headless}</argLine>
          <trimStackTrace>false</trimStackTrace>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <!-- the job jar: this module, the aerkit core and its dependencies; Flink is provided -->
              <finalName>aerkit-flink-job</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>io.aerkit.flink.FlinkMain</mainClass>
                </transformer>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes><exclude>META-INF/*.SF</exclude><exclude>META-INF/*.DSA</exclude><exclude>META-INF/*.RSA</exclude></excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
