// engine: pure Kotlin/JVM (no android.*). Maven twin: engine/pom.xml. Java 17 and JUnit 5: the root build.gradle.kts.
plugins {
    `java-library`
    // src/testFixtures/kotlin: the Gl test doubles and the package-stack check every module's tests share
    `java-test-fixtures`
    alias(libs.plugins.kotlin.jvm)
}

kotlin {
    // Explicit API mode (strict), as engine/pom.xml's -Xexplicit-api=strict: ExplicitApiModeTest keeps them together.
    explicitApi()
}

dependencies {
    api(libs.joml) // JOML types are part of the engine's API
    testImplementation(platform(libs.junit.bom))
    testImplementation(libs.junit.jupiter)
    testImplementation(libs.jqwik)
    testRuntimeOnly(libs.junit.platform.launcher)
}
