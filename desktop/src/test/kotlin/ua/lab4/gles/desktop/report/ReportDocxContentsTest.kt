package ua.lab4.gles.desktop.report

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.NeedsHeadlessGl

/**
 * What the written report's DOCX ([WrittenReport]) holds, in order: a listing with its file's lines and their
 * numbers, the chosen sources in the assignment's order, the five section headings, and the seven questions with
 * answers that point to the lines, after the conclusions and not in the task.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportDocxContentsTest {
    private val report get() = WrittenReport.get()
    private val docx get() = report.docx

    @Test
    fun `a listing holds its file's lines with their numbers`() {
        val blocks = docx.blocks
        val title = blocks.indexOfFirst {
            docx.style(it) == "ListingTitle" &&
                docx.texts(it).endsWith("shaders/lit.vert")
        }
        assertTrue(title >= 0, "a listing of lit.vert")
        val code = blocks[title + 1]
        assertEquals("SourceCode", docx.style(code))
        val lines = Regex("<w:t(?:\\s[^>]*)?>([^<]*)</w:t>").findAll(code).map { it.groupValues[1] }.toList()
        val file = File(WrittenReport.root, "engine/src/main/resources/ua/lab4/gles/shaders/lit.vert").readLines()
        val numbered = lines.mapNotNull { Regex("^\\s*(\\d+)  (.*)$").find(it)?.groupValues }
        assertEquals((1..file.size).toList(), numbered.map { it[1].toInt() }, "every line, numbered from 1")
        for (n in numbered) {
            val source = file[n[1].toInt() - 1].replace("\t", "    ")
            assertTrue(
                source.startsWith(n[2].replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&")),
                "line ${n[1]}"
            )
        }
        assertEquals(lines.size - 1, Regex("<w:br/>").findAll(code).count(), "one line break between lines")
    }

    @Test
    fun `sources in the assignment's order, the menu and the manifest among them, questions after the conclusions`() {
        val body = docx.texts(report.document)
        val order =
            listOf(
                "phong.frag",
                "lighting.glsl",
                "MeshBuilder.kt",
                "Lighting.kt",
                "PyramidScene.kt",
                "LabSurfaceView.kt",
                "modes.xml",
                "AndroidManifest.xml"
            )
        val at = order.map { body.indexOf("– " + it).takeIf { i -> i >= 0 } ?: body.indexOf(it) }
        assertTrue(at.all { it >= 0 } && at == at.sorted(), "listing order $order at $at")
        val headings = docx.blocks.filter { docx.style(it) == "Heading1" }.map { docx.texts(it) }
        assertEquals(
            listOf(
                "1 Варіант завдання",
                "2 Вихідні тексти",
                "3 Ілюстрації (знімки екрана)",
                "4 Висновки",
                "5 Контрольні запитання"
            ),
            headings
        )
        val questions = docx.blocks.filter { docx.style(it) == "Question" }.map { docx.texts(it) }
        assertEquals((1..7).toList(), questions.map { it.substringBefore(". ").toInt() }, "$questions")
        val answers = body.substringAfter("5 Контрольні запитання")
        assertTrue(Regex("lighting\\.glsl, рядки \\d+").containsMatchIn(answers), "answers point to the lines")
        assertTrue(Regex("lighting\\.glsl, рядок \\d+").containsMatchIn(answers), "one line is «рядок N»")
        assertFalse(Regex("рядки \\d++(?!, \\d)").containsMatchIn(answers), "«рядки» only for several lines")
        assertTrue(answers.contains("reflect") && answers.contains("MeshBuilder.kt"))
        val task = body.substringBefore("2 Вихідні тексти")
        assertFalse(
            task.contains("Що таке модель відбиття світла"),
            "the questions once, in section 5, not in the task"
        )
    }
}
