<?xml version="1.0" encoding="UTF-8"?>
<!-- engine: pure Kotlin/JVM (no android.*): GL interface, mesh builder, shaders, scenes, input. -->
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>ua.lab4.gles</groupId>
    <artifactId>lab4-parent</artifactId>
    <version>1.0</version>
  </parent>
  <artifactId>lab4-engine</artifactId>

  <dependencies>
    <dependency>
      <groupId>org.jetbrains.kotlin</groupId>
      <artifactId>kotlin-stdlib</artifactId>
    </dependency>
    <dependency>
      <groupId>org.joml</groupId>
      <artifactId>joml</artifactId>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <sourceDirectory>src/main/kotlin</sourceDirectory>
    <testSourceDirectory>src/test/kotlin</testSourceDirectory>
    <plugins>
      <plugin>
        <groupId>org.jetbrains.kotlin</groupId>
        <artifactId>kotlin-maven-plugin</artifactId>
        <!-- Explicit API mode (strict): every public declaration says so, with its type; the rest is internal.
             engine/build.gradle.kts sets the same (explicitApi()); ExplicitApiModeTest keeps them together. -->
        <executions>
          <execution>
            <!-- the main sources only: tests need no declared API -->
            <id>default-compile</id>
            <configuration>
              <args combine.children="append"><arg>-Xexplicit-api=strict</arg></args>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The test fixtures every module's tests share (RecordingGl, FaultyGl, PackageStack): a source folder of
           their own, compiled with the engine's tests and published as the engine's test-jar with nothing else in
           it; app and desktop depend on it with <type>test-jar</type>. Gradle: the java-test-fixtures plugin, whose
           default folder is the same src/testFixtures/kotlin. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>build-helper-maven-plugin</artifactId>
        <executions>
          <execution>
            <id>add-test-fixtures</id>
            <phase>generate-test-sources</phase>
            <goals><goal>add-test-source</goal></goals>
            <configuration><sources><source>${project.basedir}/src/testFixtures/kotlin</source></sources></configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <id>test-fixtures-jar</id>
            <goals><goal>test-jar</goal></goals>
            <configuration><includes><include>ua/lab4/gles/engine/testing/**</include></includes></configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
