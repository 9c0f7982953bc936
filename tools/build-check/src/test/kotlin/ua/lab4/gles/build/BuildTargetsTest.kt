package ua.lab4.gles.build

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test

/**
 * What both builds target: the app's identity and SDK levels from gradle.properties (the one place), SDK 36 and
 * android-all 16, Java 17 for the JVM modules through the root build.gradle.kts without a toolchain, and Gradle's
 * unit tests without the Maven-only IT classes. Fails naming what differs.
 */
class BuildTargetsTest {
    private val files = BuildFiles()
    private val modules = files.modules
    private val props = files.properties("gradle.properties")

    @Test
    fun `SDK levels and identity come from gradle_properties in both builds`() {
        val app = files.gradle("app/build.gradle.kts")
        for ((dsl, key) in listOf(
            "namespace" to "lab4.applicationId",
            "applicationId" to "lab4.applicationId",
            "compileSdk" to "lab4.compileSdk",
            "minSdk" to "lab4.minSdk",
            "targetSdk" to "lab4.targetSdk",
            "versionCode" to "lab4.versionCode",
            "versionName" to "lab4.versionName"
        )) {
            assertTrue(
                Regex("""$dsl = prop\("$key"\)""").containsMatchIn(app),
                "app/build.gradle.kts: $dsl must read $key"
            )
        }
        assertEquals(props["lab4.targetSdk"], props["lab4.compileSdk"], "compileSdk = targetSdk")
        assertFalse(
            files.gradle("app/src/main/AndroidManifest.xml").contains("<uses-sdk"),
            "AGP rejects uses-sdk in the manifest"
        )
        // That the APK Maven packages says the same is ApkIT's (app), which reads its manifest.
    }

    @Test
    fun `JVM modules target Java 17 without a toolchain, which Android Studio's JBR 21 could not resolve`() {
        // The root build.gradle.kts sets them once for every module with the Kotlin JVM plugin.
        val conventions = files.gradle("build.gradle.kts")
            .substringAfter("plugins.withId(\"org.jetbrains.kotlin.jvm\")")
        assertTrue(conventions.contains("sourceCompatibility = JavaVersion.VERSION_17"), "sourceCompatibility 17")
        assertTrue(conventions.contains("targetCompatibility = JavaVersion.VERSION_17"), "targetCompatibility 17")
        assertTrue(conventions.contains("jvmTarget.set(JvmTarget.JVM_17)"), "Kotlin jvmTarget 17")
        assertTrue(conventions.contains("useJUnitPlatform()"), "JUnit 5 tests")
        for (m in modules - "app") {
            val build = files.gradle("$m/build.gradle.kts")
            assertTrue(build.contains("alias(libs.plugins.kotlin.jvm)"), "$m: a Kotlin JVM module gets the conventions")
        }
        for (m in modules + "") {
            val build = files.gradle("$m/build.gradle.kts".removePrefix("/"))
            assertFalse(build.contains("jvmToolchain("), "$m/build.gradle.kts: no jvmToolchain (no resolver in Studio)")
        }
        assertEquals("17", files.pomProperties().text("kotlin.compiler.jvmTarget"), "Maven jvmTarget")
        assertFalse(
            props.containsKey("android.useAndroidX"),
            "android.useAndroidX=false breaks Robolectric under AGP 9"
        )
    }

    @Test
    fun `compile and target SDK 36, and Gradle's unit tests leave the Maven-only IT classes out`() {
        assertEquals("36", props["lab4.targetSdk"], "Google Play requires API 36 since 2026-08-31")
        assertTrue(
            files.pomProperties().text("android.all.version")!!.startsWith("16-"),
            "android-all 16"
        )
        for (m in listOf("app", "desktop")) {
            val build = files.gradle("$m/build.gradle.kts")
            assertTrue(build.contains("exclude(\"**/*IT.class\")"), "$m: Gradle test runs *IT")
        }
    }
}
