package ua.lab4.gles.desktop.report

import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Assumptions.assumeTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.NeedsHeadlessGl

/**
 * The written report's PDF ([WrittenReport], where LibreOffice is installed; required under Maven): A4, at most 40
 * pages, page 1 the title page alone without a number, the task from page 2, which shows «2». Read with poppler's
 * pdfinfo and pdftotext.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportPdfTest {
    @Test
    fun `the PDF has at most 40 pages and page 1 is the title page alone`() {
        val pdf = WrittenReport.get().pdf
        if (System.getProperty("lab4.requireTools") != "true") assumeTrue(pdf != null, "LibreOffice not installed")
        val pdfinfo = RequiredToolsPath.find("pdfinfo") ?: error("pdfinfo missing (Debian package poppler-utils)")
        val info = run(pdfinfo, pdf!!.path)
        val pages = Regex("Pages:\\s+(\\d+)").find(info)!!.groupValues[1].toInt()
        assertTrue(pages <= 40, "$pages pages")
        assertTrue(info.contains("595") && info.contains("841"), "A4: $info")
        val pdftotext = RequiredToolsPath.find("pdftotext")!!
        val first = run(pdftotext, "-f", "1", "-l", "1", "-layout", pdf.path, "-")
        assertTrue(first.contains("МІНІСТЕРСТВО") && first.contains("ЗВІТ") && first.contains("Олена Коваленко"), first)
        assertFalse(
            first.contains("Варіант завдання") || first.contains("Лістинг"),
            "page 1 holds the title page only: $first"
        )
        assertFalse(Regex("(?m)^\\s*1\\s*$").containsMatchIn(first), "no page number on the title page")
        val second = run(pdftotext, "-f", "2", "-l", "2", "-layout", pdf.path, "-")
        assertTrue(second.contains("1 Варіант завдання"), "the task starts on page 2: $second")
        assertTrue(
            Regex("(?m)^\\s*2\\s*$").containsMatchIn(second.lines().take(3).joinToString("\n")),
            "page 2 shows «2»: $second"
        )
    }

    private fun run(vararg command: String): String {
        val p = ProcessBuilder(*command).redirectErrorStream(true).start()
        val text = p.inputStream.bufferedReader().readText()
        check(p.waitFor() == 0) { text }
        return text
    }
}
