// engine: pure Kotlin/JVM (no android.*). Maven twin: engine/pom.xml.
// Java 17 bytecode without a toolchain: Android Studio runs Gradle on its bundled JBR 21 and has no toolchain
// resolver, so a Java 17 toolchain would fail there ("Cannot find a Java installation ... matching 17").
import org.jetbrains.kotlin.gradle.dsl.JvmTarget

plugins {
    `java-library`
    // src/testFixtures/kotlin: the Gl test doubles and the package-stack check every module's tests share
    `java-test-fixtures`
    alias(libs.plugins.kotlin.jvm)
}

java {
    sourceCompatibility = JavaVersion.VERSION_17
    targetCompatibility = JavaVersion.VERSION_17
}

kotlin {
    // Explicit API mode (strict), as engine/pom.xml's -Xexplicit-api=strict: ExplicitApiModeTest keeps them together.
    explicitApi()
    compilerOptions {
        jvmTarget.set(JvmTarget.JVM_17)
    }
}

dependencies {
    api(libs.joml) // JOML types are part of the engine's API
    testImplementation(platform(libs.junit.bom))
    testImplementation(libs.junit.jupiter)
    testImplementation(libs.jqwik)
    testRuntimeOnly(libs.junit.platform.launcher)
}

tasks.test {
    useJUnitPlatform()
}
