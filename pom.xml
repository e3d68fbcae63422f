<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>io.aerkit</groupId>
  <artifactId>aerkit</artifactId>
  <version>0.1.0</version>
  <packaging>jar</packaging>
  <name>aerkit</name>
  <description>Event-camera library and tools: readers, per-event filter pipeline, line, feature, marker and motion algorithms.</description>
  <licenses>
    <license><name>Apache-2.0</name><url>https://www.apache.org/licenses/LICENSE-2.0</url></license>
  </licenses>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- A separate build directory may be chosen with -Daerkit.buildDir=... (parallel work trees). -->
    <aerkit.buildDir>${project.basedir}/target</aerkit.buildDir>
    <!-- Tests run headless unless a display is offered: -Daerkit.headless=false (CI, under Xvfb). -->
    <aerkit.headless>true</aerkit.headless>
    <junit.version>5.14.2</junit.version>
    <skipTests>false</skipTests>
    <!-- the Flink module's build (profile "flink" below) is skipped with the tests, or alone with -DskipFlink -->
    <skipFlink>${skipTests}</skipFlink>
    <!-- what the nested build of aerkit-flink runs (profile "flink" below) -->
    <aerkit.flink.goals>test</aerkit.flink.goals>
  </properties>

  <dependencies>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId><version>4.7.7</version></dependency>
    <dependency><groupId>org.openpnp</groupId><artifactId>opencv</artifactId><version>4.9.0-0</version></dependency>
    <dependency><groupId>com.google.flatbuffers</groupId><artifactId>flatbuffers-java</artifactId><version>25.2.10</version></dependency>
    <dependency><groupId>at.yawk.lz4</groupId><artifactId>lz4-java</artifactId><version>1.10.2</version></dependency>
    <dependency><groupId>com.github.luben</groupId><artifactId>zstd-jni</artifactId><version>1.5.7-4</version></dependency>
    <dependency><groupId>com.formdev</groupId><artifactId>flatlaf</artifactId><version>3.5.4</version></dependency>
    <dependency><groupId>org.knowm.xchart</groupId><artifactId>xchart</artifactId><version>3.8.8</version></dependency>
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId><version>2.23.0</version></dependency>
    <dependency><groupId>org.snakeyaml</groupId><artifactId>snakeyaml-engine</artifactId><version>2.9</version></dependency>
    <!-- ROS 1 bags' bz2 chunks -->
    <dependency><groupId>org.apache.commons</groupId><artifactId>commons-compress</artifactId><version>1.28.0</version></dependency>
    <!-- ROS 2 bags' .db3 storage -->
    <dependency><groupId>org.xerial</groupId><artifactId>sqlite-jdbc</artifactId><version>3.54.1.0</version></dependency>
    <!-- HDF5 (DSEC); Blosc is added as a jhdf filter plug-in (io.aerkit.io.hdf5.BloscFilter) -->
    <dependency><groupId>io.jhdf</groupId><artifactId>jhdf</artifactId><version>0.13.0</version></dependency>
    <!-- libdeflate (native, bundled for Linux, macOS, Windows) inflates HDF5 gzip chunks about 1.7x faster than the JDK's zlib -->
    <dependency><groupId>com.fulcrumgenomics</groupId><artifactId>jlibdeflate</artifactId><version>0.1.0</version></dependency>
    <!-- Delaunay triangulation of the active pixels for motion segmentation (io.aerkit.segment). -->
    <dependency><groupId>org.locationtech.jts</groupId><artifactId>jts-core</artifactId><version>1.20.0</version></dependency>
    <!-- jhdf logs through slf4j: without a provider it warns on every run -->
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-nop</artifactId><version>2.0.18</version><scope>runtime</scope></dependency>

    <dependency><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter</artifactId><version>${junit.version}</version><scope>test</scope></dependency>
    <dependency><groupId>net.jqwik</groupId><artifactId>jqwik</artifactId><version>1.9.3</version><scope>test</scope></dependency>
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
          <compilerArgs><arg>-Xlint:all,-processing,-serial</arg></compilerArgs>
          <annotationProcessorPaths>
            <path><groupId>info.picocli</groupId><artifactId>picocli-codegen</artifactId><version>4.7.7</version></path>
          </annotationProcessorPaths>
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
        <configuration>
          <archive><manifest><mainClass>io.aerkit.cli.Main</mainClass><addDefaultImplementationEntries>true</addDefaultImplementationEntries></manifest></archive>
        </configuration>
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
              <finalName>aerkit-all</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>io.aerkit.cli.Main</mainClass>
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
  <!-- The Flink runner (aerkit-flink/, its own Maven module so this library keeps no Flink
       dependency) is built and tested by the same `mvn test`: after this module's tests, its
       classes are installed as io.aerkit:aerkit into the local repository under a version of this
       build directory's own (0.1.0-in<the build directory's path, as letters, digits and '_'>), so
       two checkouts or build directories testing at once each build the module against the core
       they just compiled, and the module's own build runs against it (its reports in
       ${aerkit.buildDir}/aerkit-flink). Off with -Dtest=... (a targeted run of this module's
       tests) and -DskipFlink (and with -DskipTests). -Daerkit.flink.goals="..." runs other goals
       in the module (the launcher packages the job jar this way). -->
  <profiles>
    <profile>
      <id>flink</id>
      <activation>
        <file><exists>${basedir}/aerkit-flink/pom.xml</exists></file>
        <property><name>!test</name></property>
      </activation>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-antrun-plugin</artifactId>
            <version>3.1.0</version>
            <executions>
              <execution>
                <id>aerkit-flink</id>
                <phase>test</phase>
                <goals><goal>run</goal></goals>
                <configuration>
                  <skip>${skipFlink}</skip>
                  <target>
                    <!-- the core's version for this build directory (see above), its jar and its pom with that version -->
                    <loadresource property="core.tag">
                      <string value="${aerkit.buildDir}"/>
                      <filterchain><tokenfilter><replaceregex pattern="[^A-Za-z0-9]+" replace="_" flags="g"/></tokenfilter></filterchain>
                    </loadresource>
                    <property name="core.version" value="${project.version}-in${core.tag}"/>
                    <property name="core.dir" value="${aerkit.buildDir}/aerkit-flink-core"/>
                    <property name="core.jar" value="${core.dir}/aerkit-${core.version}.jar"/>
                    <property name="core.pom" value="${core.dir}/aerkit-${core.version}.pom"/>
                    <condition property="nested.offline" value="-o" else="-B">
                      <equals arg1="${settings.offline}" arg2="true"/>
                    </condition>
                    <delete dir="${core.dir}" quiet="true"/>
                    <jar destfile="${core.jar}" basedir="${project.build.outputDirectory}"/>
                    <copy file="${basedir}/pom.xml" tofile="${core.pom}">
                      <filterchain><tokenfilter><filetokenizer/>
                        <replaceregex pattern="(&lt;artifactId&gt;aerkit&lt;/artifactId&gt;\s*&lt;version&gt;)[^&lt;]*" replace="\1${core.version}"/>
                      </tokenfilter></filterchain>
                    </copy>
                    <exec executable="${maven.home}/bin/mvn" dir="${basedir}/aerkit-flink" failonerror="true">
                      <arg value="-B"/>
                      <arg value="${nested.offline}"/>
                      <arg value="install:install-file"/>
                      <arg value="-Dfile=${core.jar}"/>
                      <arg value="-DpomFile=${core.pom}"/>
                      <arg line="${aerkit.flink.goals}"/>
                      <arg value="-Daerkit.core.version=${core.version}"/>
                      <arg value="-Daerkit.buildDir=${aerkit.buildDir}/aerkit-flink"/>
                      <arg value="-Daerkit.headless=${aerkit.headless}"/>
                    </exec>
                  </target>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
