package ua.lab4.gles.desktop

import java.io.File
import java.nio.file.Path
import java.util.zip.ZipFile
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Assumptions.assumeTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows
import org.junit.jupiter.api.extension.ExtendWith
import org.junit.jupiter.api.io.TempDir

/**
 * The report kit: the report builds from the project as cloned, holds every source file (found here by walking
 * the folders, not from the report's own list) with line numbers and every figure with its parameters; the DOCX
 * pandoc makes holds the figures as images; a bad argument is one clear line and exit code 2.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportTest {
    @TempDir
    lateinit var dir: Path

    private val root = File("..").canonicalFile

    @Test
    fun `the report has the title page, every source file with line numbers, every figure, and prompts only`() {
        val out = dir.toFile()
        val md = Report.build(ReportOptions(name = "Іван Петренко", group = "ІП-11", out = out, root = root)).readText()
        assertTrue(md.contains("| Студент | Іван Петренко |"), "title page")
        assertTrue(md.contains("## Варіант завдання") && md.contains("Nine Cubes"), "the task")
        val sources = listOf("app/src/main/kotlin", "engine/src/main/kotlin").flatMap { folder ->
            File(root, folder).walk().filter { it.extension == "kt" }.map { it.relativeTo(root).path }.toList()
        } + File(root, "engine/src/main/resources/ua/lab4/gles/shaders").listFiles()!!.map { it.relativeTo(root).path }
        assertTrue(sources.size > 40, "found ${sources.size} source files")
        for (path in sources) assertTrue(md.contains("### $path\n"), "report lacks $path")
        val phong = File(root, "engine/src/main/resources/ua/lab4/gles/shaders/phong.frag").readLines()
        assertTrue(md.contains("%4d  %s".format(phong.size, phong.last())), "line-numbered sources")
        val figures = File(out, "figures").listFiles { f -> f.extension == "png" }!!.map { it.name }
        assertTrue(figures.containsAll(listOf("pyramid-specular.png", "diffuse-ambient-noF.png", "cubes-sum.png")))
        for (png in figures) assertTrue(md.contains("(figures/$png)"), "report lacks the figure $png")
        assertEquals(figures.size, Regex("""\| Ka \| Kd \|""").findAll(md).count(), "a parameter table per figure")
        val conclusions = md.substringAfter("## Висновки")
        assertTrue(conclusions.lines().filter { it.isNotBlank() }.all { it.startsWith("- *") }, "prompts only")

        val docx = Report.docx(File(out, "report.md"))
        if (System.getProperty("lab4.requireTools") != "true") assumeTrue(docx != null, "pandoc not installed")
        ZipFile(docx!!).use { zip ->
            val media = zip.entries().toList().count { it.name.startsWith("word/media/") }
            assertEquals(figures.size, media, "every figure is an image in the DOCX")
            val document = zip.getInputStream(zip.getEntry("word/document.xml")).bufferedReader().readText()
            assertTrue(document.contains("<w:drawing>") && document.contains("Іван Петренко"), "the DOCX body")
        }
    }

    @Test
    fun `a bad argument is one clear line and exit code 2`() {
        assertThrows<IllegalArgumentException> { ReportOptions.parse(arrayOf("--lang", "fr")) }
        assertThrows<IllegalArgumentException> { ReportOptions.parse(arrayOf("--name")) }
        assertThrows<IllegalArgumentException> { ReportOptions.parse(arrayOf("--colour", "red")) }
        val result = runMain("ua.lab4.gles.desktop.ReportMain", "--lang", "fr")
        assertEquals(2, result.exitCode)
        assertEquals(listOf("--lang wants uk or en, got fr"), result.stderr.trim().lines())
    }
}
