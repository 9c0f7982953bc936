package ua.lab4.gles.desktop.report

import java.io.File
import java.util.zip.ZipFile
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.NeedsHeadlessGl

/**
 * The figures of the written report's DOCX ([WrittenReport]): every picture inside the text area and in the
 * package; captions «Рисунок N – …» below figures and «Таблиця N – …» above tables, numbered in order like the
 * listings, one parameter table per mode.
 */
@ExtendWith(NeedsHeadlessGl::class)
class ReportDocxFiguresTest {
    private val report get() = WrittenReport.get()
    private val docx get() = report.docx

    @Test
    fun `every picture fits the text area, side by side ones together`() {
        val width = PageGeometry.TEXT_WIDTH * EMU_PER_TWIP
        val height = PageGeometry.TEXT_HEIGHT * EMU_PER_TWIP
        val paragraphs = docx.blocks.filter { it.contains("<wp:extent") }
        assertTrue(paragraphs.size >= 7, "menu, four modes, probe, three terms: ${paragraphs.size}")
        for (p in paragraphs) {
            val extents = Regex("<wp:extent cx=\"(\\d+)\" cy=\"(\\d+)\"").findAll(p).map {
                it.groupValues[1].toLong() to it.groupValues[2].toLong()
            }.toList()
            assertTrue(extents.sumOf { it.first } <= width, "pictures wider than the text area: $extents")
            assertTrue(extents.all { it.second <= 12 * EMU_PER_CM }, "a picture taller than 12 cm: $extents")
            assertTrue(extents.all { it.second <= height })
            val embed = Regex("r:embed=\"([^\"]+)\"").find(p)!!.groupValues[1]
            assertTrue(docxHasImage(report.file, embed), "picture $embed is in the package")
        }
    }

    private fun docxHasImage(file: File, relation: String): Boolean = ZipFile(file).use { zip ->
        val rels = zip.getInputStream(zip.getEntry("word/_rels/document.xml.rels")).bufferedReader().readText()
        val target = Regex("Id=\"$relation\"[^>]*Target=\"([^\"]+)\"|Target=\"([^\"]+)\"[^>]*Id=\"$relation\"")
            .find(rels)?.groupValues?.drop(1)?.firstOrNull { it.isNotEmpty() } ?: return false
        zip.getEntry("word/" + target.removePrefix("/word/"))?.let { it.size > 0 } ?: false
    }

    @Test
    fun `figures, tables and listings are numbered in order, captions in ДСТУ style and place`() {
        val blocks = docx.blocks
        fun numbers(style: String, word: String) = blocks.filter { docx.style(it) == style }.map { docx.texts(it) }
            .map { caption ->
                val m = Regex("^$word (\\d+) – \\S").find(caption)
                assertTrue(m != null, "«$caption» is not «$word N – Назва»")
                assertFalse(caption.endsWith("."), "no dot after a caption: $caption")
                m!!.groupValues[1].toInt()
            }
        val figures = numbers("ImageCaption", "Рисунок")
        assertTrue(figures.size >= 7)
        assertEquals((1..figures.size).toList(), figures)
        val tables = numbers("TableCaption", "Таблиця")
        assertEquals((1..tables.size).toList(), tables)
        blocks.forEachIndexed { i, b ->
            when (docx.style(b)) {
                "ImageCaption" -> assertTrue(blocks[i - 1].contains("<w:drawing>"), "a figure's caption is below it")
                "TableCaption" -> assertTrue(blocks[i + 1].startsWith("<w:tbl>"), "a table's caption is above it")
            }
        }
        val tableCaptions = blocks.filter { docx.style(it) == "TableCaption" }.map { docx.texts(it) }
        for (mode in listOf("Diffuse lighting", "Specular lighting", "Pyramid", "Nine Cubes")) {
            assertEquals(1, tableCaptions.count { it.contains("Параметри режиму $mode") }, "one table for $mode")
        }
        val listings = numbers("ListingTitle", "Лістинг")
        assertEquals((1..listings.size).toList(), listings)
    }

    private companion object {
        const val EMU_PER_TWIP = 635L
        const val EMU_PER_CM = 360000L
    }
}
