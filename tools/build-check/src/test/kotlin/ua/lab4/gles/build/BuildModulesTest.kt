package ua.lab4.gles.build

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test

/**
 * Both builds have the same modules (settings.gradle.kts and the Maven reactor, less the Maven-only tools/) and the
 * same source folders: the default ones, the same extra ones, and test fixtures in the same modules. Fails naming
 * what differs.
 */
class BuildModulesTest {
    private val files = BuildFiles()
    private val modules = files.modules

    @Test
    fun `the same modules in settings_gradle_kts and the Maven reactor`() {
        val maven = modules
        val settings = files.gradle("settings.gradle.kts")
        val include = Regex("""include\(([^)]*)\)""").find(settings)!!.groupValues[1]
        val gradleModules = Regex("\"(:?[^\"]+)\"").findAll(include).map {
            it.groupValues[1].removePrefix(":")
        }.toList()
        assertEquals(maven.sorted(), gradleModules.sorted())
        assertTrue(settings.contains("rootProject.name = \"Lab4_GLES\""))
        for (m in maven) assertTrue(File(files.root, "$m/build.gradle.kts").isFile, "$m/build.gradle.kts missing")
    }

    @Test
    fun `both builds use the default source folders`() {
        for (m in modules) {
            val build = files.pom("$m/pom.xml").child("build")!!
            assertEquals("src/main/kotlin", build.text("sourceDirectory"), "$m main sources")
            assertEquals("src/test/kotlin", build.text("testSourceDirectory"), "$m test sources")
            val gradle = files.gradle("$m/build.gradle.kts")
            val extra = Regex("""srcDir\("([^"]+)"\)""").findAll(gradle).map { it.groupValues[1] }
            val mavenExtra = build.child("plugins")?.children("plugin").orEmpty().flatMap { it.descendants("source") }
                .map { it.textContent.trim().removePrefix("\${project.basedir}/") }
                .filter { it.startsWith("src/") }
            assertEquals(
                mavenExtra.filter { it != TEST_FIXTURES },
                extra.toList(),
                "$m: the extra source folders (the app's screens program) are the same in both builds"
            )
            // Gradle's java-test-fixtures plugin reads src/testFixtures/kotlin; Maven adds the folder to the tests
            // and publishes it as the test-jar the other modules use.
            val fixtures = TEST_FIXTURES in mavenExtra
            assertEquals(fixtures, gradle.contains("`java-test-fixtures`"), "$m test fixtures")
            assertEquals(fixtures, build.descendants("goal").any { it.textContent.trim() == "test-jar" }, "$m test-jar")
            assertTrue(File(files.root, "$m/src/main/kotlin").isDirectory)
        }
        assertTrue(File(files.root, "app/src/main/AndroidManifest.xml").isFile, "AGP's default manifest location")
        assertTrue(File(files.root, "app/src/main/res").isDirectory, "AGP's default res location")
        assertTrue(File(files.root, "engine/src/main/resources/ua/lab4/gles/shaders").isDirectory)
    }

    private companion object {
        const val TEST_FIXTURES = "src/testFixtures/kotlin"
    }
}
