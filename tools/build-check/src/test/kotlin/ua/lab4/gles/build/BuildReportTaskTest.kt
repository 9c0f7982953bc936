package ua.lab4.gles.build

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test

/**
 * Gradle's `report` task (desktop/build.gradle.kts) runs the program `./lab4 report` runs, with report.properties
 * holding one key for each of its options, and Studio's shared run configuration `.run/Lab4 report.run.xml` runs
 * that task. Fails naming what differs.
 */
class BuildReportTaskTest {
    private val files = BuildFiles()
    private val root = files.root

    @Test
    fun `the report task, its main class, report_properties and Studio's run configuration match _lab4 report`() {
        // desktop/build.gradle.kts: tasks.register<JavaExec>("report") { ... }, the program ./lab4 report runs
        val desktop = files.gradle("desktop/build.gradle.kts")
        val match = Regex("""tasks\.register<JavaExec>\("(\w+)"\) \{\n(.*?)\n}""", RegexOption.DOT_MATCHES_ALL)
            .find(desktop) ?: error("desktop/build.gradle.kts registers no JavaExec task")
        val (task, body) = match.destructured
        assertEquals("report", task, "the Gradle task's name")
        assertTrue(body.contains("classpath = sourceSets.main.get().runtimeClasspath"), "report: the runtime classpath")
        assertTrue(body.contains("workingDir = rootProject.projectDir"), "report: runs in the project folder")
        val main = Regex("""mainClass\.set\("([\w.]+)"\)""").find(body)?.groupValues?.get(1) ?: error("no mainClass")
        val lab4 = Regex("""desktop_run ${Regex.escape(main)}\b""")
        assertTrue(lab4.containsMatchIn(files.gradle("lab4")), "./lab4 report runs $main")
        assertTrue(hasMain("desktop", main), "$main: no main in desktop/src/main/kotlin")
        val compiled = File(root, "desktop/target/classes")
        if (compiled.isDirectory) {
            assertTrue(File(compiled, main.replace('.', '/') + ".class").isFile, "$main not in Maven's $compiled")
        }

        // its --config file names every option of the program (docs/report/usage.txt is ReportCommand's usage)
        val config = Regex("""args\("--config", rootProject\.file\("([^"]+)"\)\.path\)""").find(body)
            ?.groupValues?.get(1) ?: error("report: args(\"--config\", rootProject.file(...).path)")
        val usage = File(root, "docs/report/usage.txt").readText()
        val options = Regex("""^ +(?:-\w, )?--([a-z-]+)""", RegexOption.MULTILINE).findAll(usage)
            .map { it.groupValues[1] }.toSet() - setOf("help", "config")
        val keys = File(root, config).readLines().map { it.trim() }.filter { it.isNotEmpty() && !it.startsWith("#") }
            .map { it.substringBefore('=').trim() }
        assertEquals(options.sorted(), keys.sorted(), "$config: one key for each option of docs/report/usage.txt")

        // .run/: a shared Gradle run configuration, «Lab4 report», running :desktop:report in the project
        val run = files.pom(".run/Lab4 report.run.xml")
        assertEquals("ProjectRunConfigurationManager", run.getAttribute("name"))
        val configuration = run.child("configuration")!!
        assertEquals("Lab4 report", configuration.getAttribute("name"))
        assertEquals("GradleRunConfiguration", configuration.getAttribute("type"))
        assertEquals("Gradle", configuration.getAttribute("factoryName"))
        val settings = configuration.child("ExternalSystemSettings")!!.children("option").associateBy {
            it.getAttribute("name")
        }
        assertEquals("\$PROJECT_DIR\$", settings["externalProjectPath"]?.getAttribute("value"))
        assertEquals("GRADLE", settings["externalSystemIdString"]?.getAttribute("value"))
        val tasks = settings["taskNames"]!!.descendants("option").map { it.getAttribute("value") }
        assertEquals(listOf(":desktop:$task"), tasks, "the run configuration's Gradle task")
    }

    /** True when [module]'s Kotlin sources declare `fun main` in a file compiled to the class [main]. */
    private fun hasMain(module: String, main: String): Boolean {
        val pkg = main.substringBeforeLast('.')
        val name = main.substringAfterLast('.')
        val dir = File(root, "$module/src/main/kotlin/" + pkg.replace('.', '/'))
        return dir.listFiles { f -> f.extension == "kt" }.orEmpty().any { f ->
            val text = f.readText()
            val jvmName = Regex("""@file:JvmName\("(\w+)"\)""").find(text)?.groupValues?.get(1)
                ?: (f.nameWithoutExtension + "Kt")
            val hasMain = Regex("""^fun main\(""", RegexOption.MULTILINE).containsMatchIn(text)
            jvmName == name && text.contains("package $pkg\n") && hasMain
        }
    }
}
