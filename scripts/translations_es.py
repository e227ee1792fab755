#!/usr/bin/env python3
"""Fills resources/translations/catenaria_es.ts with the Spanish texts below. Refresh with:
  rm resources/translations/catenaria_es.ts
  /usr/lib/qt6/bin/lupdate ui/*.cpp ui/*.hpp -ts resources/translations/catenaria_es.ts
  scripts/translations_es.py resources/translations/catenaria_es.ts
Strings not listed stay untranslated and show in English."""
import html, re, sys

ES = {
 "General": "General", "Line": "Línea", "Pantographs": "Pantógrafos", "Operation": "Explotación",
 "Solver": "Cálculo", "Evaluation": "Evaluación",
 "A description good enough to find this calculation again.": "Una descripción que permita volver a encontrar este cálculo.",
 "Name": "Nombre", "Description": "Descripción", "Catenary": "Catenaria",
 "Contact wire tension": "Tensión del hilo de contacto", "Messenger wire tension": "Tensión del sustentador",
 "Rayleigh α": "Rayleigh α", "Rayleigh β": "Rayleigh β",
 "length [m]": "longitud [m]", "CW height [m]": "altura HC [m]", "encumbrance [m]": "altura de catenaria [m]",
 "pre-sag [m]": "flecha previa [m]", "droppers: positions [m]": "péndolas: posiciones [m]",
 "steady arm: mass [kg], stiffness [N/m]": "brazo de atirantado: masa [kg], rigidez [N/m]",
 "messenger support [N/m]": "apoyo del sustentador [N/m]", "fixed": "fijo",
 "pantograph": "pantógrafo", "offset [m]": "distancia [m]", "masses [kg]": "masas [kg]",
 "springs [N/m]": "muelles [N/m]", "dampers [N·s/m]": "amortiguadores [N·s/m]", "static force [N]": "fuerza estática [N]",
 "Use for the selected pantograph": "Usar para el pantógrafo seleccionado", "From the catalogue:": "Del catálogo:",
 "Add a pantograph like the last one": "Añadir un pantógrafo como el último", "Remove the last pantograph": "Quitar el último pantógrafo",
 "Speed": "Velocidad", "Leading pantograph from": "Pantógrafo delantero desde", "to": "hasta",
 "implicit (Newmark / HHT-α)": "implícito (Newmark / HHT-α)", "explicit (central differences)": "explícito (diferencias centrales)",
 "automatic (0.9 × stable step)": "automático (0,9 × paso estable)",
 "stable step of the explicit integrator: not computed": "paso estable del integrador explícito: sin calcular",
 "Compute the stable step": "Calcular el paso estable", "penalty": "penalización", "Lagrange multipliers": "multiplicadores de Lagrange",
 "every step": "cada paso", "Integrator": "Integrador", "Maximum element length": "Longitud máxima de elemento",
 "Time step": "Paso de tiempo", "Contact": "Contacto", "Penalty stiffness": "Rigidez de penalización",
 "HHT α (0 = average acceleration)": "HHT α (0 = aceleración media)", "Wire snapshots (animation)": "Instantáneas de los hilos (animación)",
 "Output sampling of heights and uplifts": "Muestreo de alturas y elevaciones",
 "stable step of the explicit integrator: %1 ms": "paso estable del integrador explícito: %1 ms",
 "Evaluation window from": "Ventana de evaluación desde", "Low-pass filter (4th-order Butterworth, zero phase)": "Filtro paso bajo (Butterworth de 4.º orden, fase nula)",
 "Cannot run: %1": "No se puede calcular: %1", "Elevation of the line (messenger sag schematic)": "Alzado de la línea (flecha del sustentador esquemática)",
 "Run": "Calcular", "Cancel": "Cancelar", "ready": "listo", "x = %1 m — %2 % — about %3 s left": "x = %1 m — %2 % — quedan unos %3 s",
 "done in %1 s": "hecho en %1 s", "Run finished: Fm %1 N, σ %2 N.": "Cálculo terminado: Fm %1 N, σ %2 N.", "cancelled": "cancelado",
 "Run cancelled; the case and the catalogue are as they were.": "Cálculo cancelado; el caso y el catálogo siguen como estaban.",
 "failed": "fallido", "The run failed: %1": "El cálculo falló: %1",
 "&File": "&Archivo", "&New case": "&Nuevo caso", "&Open case…": "&Abrir caso…", "&Save": "&Guardar", "Save &as…": "Guardar &como…",
 "&Recent cases": "Casos &recientes", "&Import case…": "&Importar caso…", "&Export case…": "&Exportar caso…",
 "Export &report…": "Exportar &informe…", "Export &video…": "Exportar &vídeo…", "&Quit": "&Salir", "&Edit": "&Edición",
 "&Undo": "&Deshacer", "&Redo": "&Rehacer", "Cu&t": "Cor&tar", "&Copy": "&Copiar", "&Paste": "&Pegar",
 "&Catalogue": "&Catálogo", "&Reports": "&Informes", "Catalogue listing (PDF)…": "Listado del catálogo (PDF)…",
 "Catalogue listing": "Listado del catálogo", "Wrote %1 (%2 pages).": "Escrito %1 (%2 páginas).", "&Tools": "&Utilidades",
 "&Linkage study…": "Estudio del &mecanismo…", "&Check the catalogue": "&Comprobar el catálogo",
 "&Back up the catalogue…": "Copia de &seguridad del catálogo…", "C&ompact the catalogue": "C&ompactar el catálogo",
 "&Help": "A&yuda", "&About Catenaria": "&Acerca de Catenaria", "Main": "Principal",
 "Opened %1; last result: Fm %2 N.": "Abierto %1; último resultado: Fm %2 N.", "Opened %1.": "Abierto %1.", "Saved %1.": "Guardado %1.",
 "Save as": "Guardar como", "Name of the new case": "Nombre del caso nuevo", " (variant)": " (variante)", "starting…": "empezando…",
 "Open a case": "Abrir un caso", "Filter by name or description…": "Filtrar por nombre o descripción…", "name": "nombre",
 "description": "descripción", "modified": "modificado", "last result": "último resultado", "Duplicate as a variant": "Duplicar como variante",
 "Catalogue — %1": "Catálogo — %1", "New row": "Fila nueva", "Delete the selected row": "Borrar la fila seleccionada",
 "Not saved: %1": "No guardado: %1", "Import case": "Importar caso", "Case files (*.json)": "Ficheros de caso (*.json)",
 "Import": "Importar", "Export case": "Exportar caso", "Run the case first: the report describes a result.": "Calcule antes el caso: el informe describe un resultado.",
 "Export report": "Exportar informe", "Run the case first: the video shows a result.": "Calcule antes el caso: el vídeo muestra un resultado.",
 "Export video": "Exportar vídeo", "Encoding the video…": "Codificando el vídeo…", "Wrote %1 (%2 frames).": "Escrito %1 (%2 fotogramas).",
 "The catalogue is sound.": "El catálogo está bien.", "Back up the catalogue": "Copia de seguridad del catálogo", "Backed up to %1.": "Copia en %1.",
 "The catalogue is compacted.": "El catálogo está compactado.", "About Catenaria": "Acerca de Catenaria", "none": "ninguno",
 "Unsaved changes": "Cambios sin guardar", "The case %1 has unsaved changes. Save them?": "El caso %1 tiene cambios sin guardar. ¿Guardarlos?",
 "contact force of pantograph 1, filtered [N] along the line": "fuerza de contacto del pantógrafo 1, filtrada [N] a lo largo de la línea",
 "Efforts — contact force along the line": "Esfuerzos — fuerza de contacto a lo largo de la línea",
 "position of the pantograph [m]": "posición del pantógrafo [m]", "contact force [N]": "fuerza de contacto [N]",
 "pantograph %1 raw": "pantógrafo %1 sin filtrar", "pantograph %1, 0–%2 Hz": "pantógrafo %1, 0–%2 Hz", "pantograph %1, wire %2": "pantógrafo %1, hilo %2",
 "Elevation — contact point height": "Elevación — altura del punto de contacto", "height [m]": "altura [m]",
 "static contact wire %1": "hilo de contacto %1 en reposo", "contact point, pantograph %1": "punto de contacto, pantógrafo %1",
 "Distribution of forces in the evaluation window": "Distribución de fuerzas en la ventana de evaluación",
 "contact force, filtered [N]": "fuerza de contacto filtrada [N]", "probability density [1/N]": "densidad de probabilidad [1/N]",
 "Effort / elevation": "Esfuerzo / elevación", "contact point above its static height [mm]": "punto de contacto sobre su altura estática [mm]",
 "pantograph %1": "pantógrafo %1", "Position / time": "Posición / tiempo", "time [s]": "tiempo [s]",
 "height above the datum [mm]": "altura sobre la referencia [mm]", "pantograph %1 head": "pantógrafo %1, cabeza",
 "pantograph %1 mass %2": "pantógrafo %1, masa %2", "contact wire at support x = %1 m": "hilo de contacto en el apoyo x = %1 m",
 "position along the line [m]": "posición a lo largo de la línea [m]", "uplift [mm]": "elevación [mm]",
 "Efforts": "Esfuerzos", "Elevation": "Elevación", "Distribution of forces": "Distribución de fuerzas", "edit": "edición",
 "Calculation report": "Informe de cálculo", "Results": "Resultados", "Statistics": "Estadísticas", "Play": "Reproducir",
 "vertical exaggeration × ": "exageración vertical × ", "Animation": "Animación", "Export %1…": "Exportar %1…", "Pause": "Pausa",
 "Results — %1": "Resultados — %1", "quantity": "magnitud", "criterion": "criterio", "loss of contact [%]": "pérdida de contacto [%]",
 "uplift at the evaluated supports [mm]": "elevación en los apoyos evaluados [mm]", "Export diagram": "Exportar diagrama",
 "Linkage study — the pantograph's four-bar frame": "Estudio del mecanismo — el cuadrilátero articulado del pantógrafo",
 "Working height y_D": "Altura de trabajo y_D", "Save the equivalent pantograph to the catalogue": "Guardar el pantógrafo equivalente en el catálogo",
 "The loop cannot close here.": "El cuadrilátero no cierra aquí.",
 "&Language": "&Idioma", "The language changes when Catenaria starts again.": "El idioma cambia al volver a abrir Catenaria.",
 "Statistics and checks": "Estadísticas y comprobaciones",
 "No wire snapshots in this result (snapshot rate 0).": "Este resultado no tiene instantáneas de los hilos (frecuencia 0).",
}

path = sys.argv[1]
ts = open(path, encoding="utf-8").read()
def fill(m):
    src = html.unescape(m.group(1))
    if src in ES:
        return m.group(0).replace('<translation type="unfinished"></translation>', "<translation>%s</translation>" % html.escape(ES[src], quote=False))
    return m.group(0)
ts = re.sub(r"<source>(.*?)</source>\s*<translation type=\"unfinished\"></translation>", fill, ts, flags=re.S)
ts = ts.replace('<TS version="2.1">', '<TS version="2.1" language="es">')
# lupdate names the contexts without the namespace; at run time tr() looks them up by the
# class's meta-object name (catenaria::ui::X), or QWidget's for widgets without Q_OBJECT.
for cls in ("MainWindow", "CaseEditor", "ResultsWindow", "LinkageDialog", "RunController"):
    ts = ts.replace("<name>%s</name>" % cls, "<name>catenaria::ui::%s</name>" % cls)
for cls in ("AnimationView", "LineElevationView", "LinkageDrawing"):
    ts = ts.replace("<name>%s</name>" % cls, "<name>QWidget</name>")
open(path, "w", encoding="utf-8").write(ts)
print("translated", sum(1 for s in ES if ("<source>%s</source>" % html.escape(s, quote=False)) in ts), "of", ts.count("<source>"))
