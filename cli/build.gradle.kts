// cli: the tools' one command-line convention on picocli, with the value types their options share.
// Maven twin: cli/pom.xml. Java 17 bytecode without a toolchain (see engine/build.gradle.kts).
import org.jetbrains.kotlin.gradle.dsl.JvmTarget

plugins {
    `java-library`
    alias(libs.plugins.kotlin.jvm)
}

java {
    sourceCompatibility = JavaVersion.VERSION_17
    targetCompatibility = JavaVersion.VERSION_17
}

kotlin {
    compilerOptions {
        jvmTarget.set(JvmTarget.JVM_17)
    }
}

dependencies {
    api(libs.picocli) // the tools' @Command classes are picocli's
    api(libs.joml) // Xyz and Rgb parse into JOML vectors
    testImplementation(platform(libs.junit.bom))
    testImplementation(libs.junit.jupiter)
    testRuntimeOnly(libs.junit.platform.launcher)
}

tasks.test {
    useJUnitPlatform()
}
