// cli: the tools' one command-line convention on picocli, with the value types their options share.
// Maven twin: cli/pom.xml. Java 17 and JUnit 5: the root build.gradle.kts.
plugins {
    `java-library`
    alias(libs.plugins.kotlin.jvm)
}

dependencies {
    api(libs.picocli) // the tools' @Command classes are picocli's
    api(libs.joml) // Xyz and Rgb parse into JOML vectors
    testImplementation(platform(libs.junit.bom))
    testImplementation(libs.junit.jupiter)
    testRuntimeOnly(libs.junit.platform.launcher)
}
