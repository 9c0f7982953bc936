// Plugins for all modules; versions in gradle/libs.versions.toml.
import org.jetbrains.kotlin.gradle.dsl.JvmTarget
import org.jetbrains.kotlin.gradle.dsl.KotlinJvmProjectExtension

plugins {
    alias(libs.plugins.android.application) apply false
    alias(libs.plugins.kotlin.jvm) apply false
}

// Every JVM module (engine, cli, desktop): Java 17 bytecode WITHOUT a toolchain (Android Studio runs Gradle on its
// bundled JBR 21 and has no toolchain resolver, so a Java 17 toolchain would fail there: "Cannot find a Java
// installation ... matching 17"), tests on JUnit 5. The Maven twin is pom.xml's kotlin.compiler.jvmTarget.
subprojects {
    plugins.withId("org.jetbrains.kotlin.jvm") {
        extensions.configure<JavaPluginExtension> {
            sourceCompatibility = JavaVersion.VERSION_17
            targetCompatibility = JavaVersion.VERSION_17
        }
        extensions.configure<KotlinJvmProjectExtension> {
            compilerOptions.jvmTarget.set(JvmTarget.JVM_17)
        }
        tasks.withType<Test>().configureEach { useJUnitPlatform() }
    }
}
